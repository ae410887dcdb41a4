// Smoothing a repaired span's change (repair_keys.h): what separation and the route around leave
// is clear but made key by key, so it can turn hard and wobble where the clip did not.
#include <algorithm>

#include "rig/forward_kinematics.h"
#include "solver/energy.h"
#include "solver/repair_keys.h"
#include "solver/separate.h"

namespace untangle::solver::repair_detail {

namespace {

// Passes over the keys, each trying these fractions of the way to the smooth change.
constexpr int kSmoothPasses = 100;
constexpr double kSmoothFractions[] = {1.0, 0.5, 0.25, 0.125, 0.0625};
// A separation target no pair falls below: separation then only brings pins back.
constexpr double kNoClearanceAsked = -1e9;
// A move smaller than this (joint-coordinate norm, radians) is not worth a check.
constexpr double kSmallestMove = 1e-6;

double pin_drift(const rig::Skeleton& skeleton, const VecX& q, const std::vector<rig::Pin>& pins) {
  if (pins.empty()) return 0.0;
  const std::vector<Vec3> at = rig::joint_positions(skeleton, q);
  double worst = 0.0;
  for (const rig::Pin& pin : pins) worst = std::max(worst, (at[pin.joint] - pin.target).norm());
  return worst;
}

}  // namespace

void smooth_change(const rig::Skeleton& skeleton, const MotionChecker& checker, const rig::KeyedMotion& clip,
                   double ta, double tb, double margin, const std::vector<std::vector<rig::Pin>>& holds,
                   rig::KeyedMotion& motion) {
  const std::vector<double>& times = motion.times;
  const size_t keys = times.size();
  if (keys < 3) return;
  size_t first = 1, last = keys - 2;  // inclusive; the clip's ends never move
  while (first <= last && times[first] <= ta) ++first;
  while (last >= first && times[last] >= tb) --last;
  if (first > last) return;
  // Coordinates of the keys from first - 1 to last + 1, each nearest the one before, and of the
  // clip at the same instants; change = pose - original.
  std::vector<VecX> pose(keys), original(keys);
  pose[first - 1] = pose_from_rotations(skeleton, motion.rotation[first - 1]);
  for (size_t i = first; i <= last + 1; ++i) pose[i] = pose_near(skeleton, motion.rotation[i], pose[i - 1]);
  for (size_t i = first - 1; i <= last + 1; ++i) original[i] = pose_near(skeleton, sample_clip(clip, times[i]), pose[i]);
  // A key clear by the margin stays so; one that was clear only of contact stays clear of that.
  std::vector<double> required(keys, margin);
  std::vector<double> allowed_drift(keys, kPinHold);
  for (size_t i = first; i <= last; ++i) {
    if (!clear_around(checker, times, motion.rotation, i, motion.interpolation, margin)) required[i] = 0.0;
    allowed_drift[i] = std::max(kPinHold, pin_drift(skeleton, pose[i], holds[i]));
  }
  for (int pass = 0; pass < kSmoothPasses; ++pass) {
    bool moved = false;
    for (size_t i = first; i <= last; ++i) {
      const double u = (times[i] - times[i - 1]) / (times[i + 1] - times[i - 1]);
      const VecX smooth = (1.0 - u) * (pose[i - 1] - original[i - 1]) + u * (pose[i + 1] - original[i + 1]);
      const VecX step = original[i] + smooth - pose[i];
      if (step.norm() < kSmallestMove) continue;
      for (const double fraction : kSmoothFractions) {
        VecX trial = pose[i] + fraction * step;
        // The step holds pins only to first order: bring them back (no clearance asked).
        if (pin_drift(skeleton, trial, holds[i]) > kPinHold) {
          SeparationOptions back;
          back.target = kNoClearanceAsked;
          back.pins = holds[i];
          trial = separate(skeleton, checker.energy().body(), trial, back).pose;
        }
        if (pin_drift(skeleton, trial, holds[i]) > allowed_drift[i]) continue;
        const std::vector<Quat> saved = motion.rotation[i];
        motion.rotation[i] = rotations_of(skeleton, trial);
        if (clear_around(checker, times, motion.rotation, i, motion.interpolation, required[i])) {
          pose[i] = trial;
          moved = true;
          break;
        }
        motion.rotation[i] = saved;
      }
    }
    if (!moved) break;
  }
}

}  // namespace untangle::solver::repair_detail

// Smoothing a repaired span's change (repair_keys.h): what separation and the route around leave
// is clear but made key by key, so it can turn hard and wobble where the clip did not.
#include <algorithm>

#include "rig/euler.h"
#include "rig/forward_kinematics.h"
#include "solver/clip_smoothness.h"
#include "solver/energy.h"
#include "solver/pin_hold.h"
#include "solver/repair_keys.h"
#include "solver/separate.h"

namespace untangle::solver::repair_detail {

namespace {

// Passes over the keys, each trying these fractions of the way to the smooth change.
constexpr int kSmoothPasses = 100;
constexpr double kSmoothFractions[] = {1.0, 0.5, 0.25, 0.125, 0.0625};
// A separation target no pair falls below: separation then only brings pins back.
constexpr double kNoClearanceAsked = -1e9;
// A move smaller than this (radians, the most any joint would turn) is not worth a check.
constexpr double kSmallestMove = 1e-4;

double pin_drift(const rig::Skeleton& skeleton, const VecX& q, const std::vector<rig::Pin>& pins) {
  rig::JointFrames frames;
  return worst_pin_drift(skeleton, q, pins, frames);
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
  // Coordinates of the keys from first - 1 to last + 1, each nearest the one before.
  std::vector<VecX> pose(keys);
  pose[first - 1] = pose_from_rotations(skeleton, motion.rotation[first - 1]);
  for (size_t i = first; i <= last + 1; ++i) pose[i] = pose_near(skeleton, motion.rotation[i], pose[i - 1]);
  // A key clear by the margin stays so; one that was clear only of contact stays clear of that.
  std::vector<double> required(keys, margin);
  std::vector<double> allowed_drift(keys, kPinHold);
  for (size_t i = first; i <= last; ++i) {
    if (!clear_around(checker, times, motion.rotation, i, motion.interpolation, margin)) required[i] = 0.0;
    allowed_drift[i] = std::max(kPinHold, pin_drift(skeleton, pose[i], holds[i]));
  }
  std::vector<std::vector<Quat>> clip_at(keys);
  for (size_t i = first - 1; i <= last + 1; ++i) clip_at[i] = sample_clip(clip, times[i]);
  // No move may turn sharper where it moves the clip (no_rougher): a move toward the neighbours'
  // change that contact stops part way can leave a cliff (on the bench slerps' routes, corners of
  // 13-47 rad/s without this, where the slerps' are 2.3-3.1). Jitter is not counted: a wobble is
  // taken out through moves that each add a reversal before the next removes two (on the
  // crossed-legs fixture, counting it left corners of 4.7 rad/s where the clip's are 1.6).
  const SmoothnessGrid grid = smoothness_grid(ta, tb);
  const ClipSmoothness clip_smoothness = measure_smoothness(clip, ta, tb);
  // Joint j's change at key k as a rotation: the clip's, then this.
  auto change = [&](size_t k, size_t j) { return clip_at[k][j].conjugate() * motion.rotation[k][j]; };
  // A key that could not move is tried again only once a neighbour (or itself) has moved.
  std::vector<bool> moved_last(keys, true), moved_now(keys, false);
  for (int pass = 0; pass < kSmoothPasses; ++pass) {
    bool moved = false;
    std::fill(moved_now.begin(), moved_now.end(), false);
    for (size_t i = first; i <= last; ++i) {
      if (!moved_last[i - 1] && !moved_last[i] && !moved_last[i + 1] && !moved_now[i - 1]) continue;
      // The smooth change at key i: its neighbours' changes slerped to its instant, joint by joint
      // (in rotations, not Euler coordinates: near gimbal lock an average of coordinates can turn a
      // joint the long way round).
      const double u = (times[i] - times[i - 1]) / (times[i + 1] - times[i - 1]);
      std::vector<Quat> smooth(clip_at[i].size());
      double distance = 0.0;
      for (size_t j = 0; j < smooth.size(); ++j) {
        smooth[j] = (clip_at[i][j] * change(i - 1, j).slerp(u, change(i + 1, j))).normalized();
        distance = std::max(distance, rig::rotation_angle_between(smooth[j], motion.rotation[i][j]));
      }
      if (distance < kSmallestMove) continue;
      const ClipSmoothness before = measure_smoothness_near(motion, grid, times[i - 1], times[i + 1]);
      for (const double fraction : kSmoothFractions) {
        std::vector<Quat> toward(smooth.size());
        for (size_t j = 0; j < smooth.size(); ++j) toward[j] = motion.rotation[i][j].slerp(fraction, smooth[j]).normalized();
        VecX trial = rig::clamp_to_limits(skeleton, pose_near(skeleton, toward, pose[i]));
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
        if (no_rougher(before, measure_smoothness_near(motion, grid, times[i - 1], times[i + 1]), clip_smoothness,
                       false) &&
            clear_around(checker, times, motion.rotation, i, motion.interpolation, required[i])) {
          pose[i] = trial;
          moved = moved_now[i] = true;
          break;
        }
        motion.rotation[i] = saved;
      }
    }
    if (!moved) break;
    moved_last.swap(moved_now);
  }
}

}  // namespace untangle::solver::repair_detail

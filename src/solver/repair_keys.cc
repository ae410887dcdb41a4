#include "solver/repair_keys.h"

#include <algorithm>
#include <cmath>

#include "rig/euler.h"
#include "rig/forward_kinematics.h"
#include "solver/energy.h"
#include "solver/key_pose.h"

namespace untangle::solver::repair_detail {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Instants at which two clips are compared over a span.
constexpr int kDeviationSamples = 64;
// rad/s: a still clip's back_and_forth is rounding (1e-13 on the bench slerps), not 0.
constexpr double kBackAndForthRounding = 1e-9;

// A key at time t between keys k and k + 1.
void insert_key(const rig::Skeleton& skeleton, const rig::KeyedMotion& clip, size_t k, double t, KeyStates& s) {
  const double u = (t - s.base.times[k]) / (s.base.times[k + 1] - s.base.times[k]);
  const auto at = static_cast<std::ptrdiff_t>(k + 1);
  const std::vector<Quat> local = sample_clip(clip, t);
  const VecX original = pose_near(skeleton, local, s.original[k]);
  const VecX change = (1.0 - u) * s.change[k] + u * s.change[k + 1];
  s.base.times.insert(s.base.times.begin() + at, t);
  s.base.rotation.insert(s.base.rotation.begin() + at, local);
  s.original.insert(s.original.begin() + at, original);
  s.change.insert(s.change.begin() + at, change);
  s.poses.insert(s.poses.begin() + at, original + change);
  s.core.insert(s.core.begin() + at, s.core[k] && s.core[k + 1]);
  s.changed.insert(s.changed.begin() + at, change.squaredNorm() > 0.0);
  s.locked.insert(s.locked.begin() + at, false);
  s.extra.insert(s.extra.begin() + at, std::max(s.extra[k], s.extra[k + 1]));
  s.pairs.insert(s.pairs.begin() + at, std::set<int>{});
}

}  // namespace

bool clear_between(const MotionChecker& checker, const std::vector<double>& times,
                   const std::vector<std::vector<Quat>>& rotations, size_t first, size_t last,
                   rig::KeyInterpolation interpolation, double margin) {
  rig::KeyedMotion around;
  around.interpolation = interpolation;
  for (size_t i = first > 0 ? first - 1 : first; i <= std::min(last + 1, times.size() - 1); ++i) {
    around.times.push_back(times[i]);
    around.rotation.push_back(rotations[i]);
  }
  return checker.check_keyed(around, margin).intersection_free;
}

bool no_rougher(const ClipSmoothness& before, const ClipSmoothness& after, const ClipSmoothness& clip,
                bool count_jitter) {
  return after.sharpest_corner <= std::max(clip.sharpest_corner, before.sharpest_corner) * (1.0 + kCornerRounding) &&
         after.back_and_forth <= std::max(clip.back_and_forth, before.back_and_forth) * (1.0 + kCornerRounding) +
                                     kBackAndForthRounding &&
         (!count_jitter || after.jitter <= std::max(clip.jitter, before.jitter));
}

bool within_limits(const rig::Skeleton& skeleton, const VecX& q) {
  return (rig::clamp_to_limits(skeleton, q) - q).cwiseAbs().maxCoeff() <= rig::kFloatAngle;
}

VecX pose_near(const rig::Skeleton& skeleton, const std::vector<Quat>& local, const VecX& reference) {
  VecX q = pose_from_rotations(skeleton, local);
  auto distance = [](const Vec3& a, const Vec3& b) {
    double d = 0.0;
    for (int c = 0; c < 3; ++c) d += std::abs(rig::wrap_angle(a[c] - b[c]));
    return d;
  };
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const Vec3 e = q.segment<3>(3 * j), r = reference.segment<3>(3 * j);
    const Vec3 twin = rig::euler_twin(e);
    // Within the joint's limits first (rig::inside_limits, as coordinates_from_local_rotation
    // decides), nearest second.
    // A key read from a file is rounded to floats, which can leave both triples a hair outside
    // (a locked axis at 1e-8): then the one nearer the limits, never its twin half a turn out.
    const rig::Joint& joint = skeleton.joint(j);
    const bool e_inside = rig::inside_limits(joint, e), twin_inside = rig::inside_limits(joint, twin);
    if (twin_inside != e_inside) {
      if (twin_inside) q.segment<3>(3 * j) = twin;
    } else if (!e_inside) {
      if (rig::limit_violation(joint, twin) < rig::limit_violation(joint, e)) q.segment<3>(3 * j) = twin;
    } else if (distance(twin, r) < distance(e, r)) {
      q.segment<3>(3 * j) = twin;
    }
  }
  return q;
}

std::vector<Quat> rotations_of(const rig::Skeleton& skeleton, const VecX& q) {
  std::vector<Quat> local(skeleton.joint_count());
  for (int j = 0; j < skeleton.joint_count(); ++j)
    local[j] = rig::local_rotation(skeleton.joint(j), q.segment<3>(3 * j));
  return local;
}

KeyStates initial_states(const rig::Skeleton& skeleton, const rig::KeyedMotion& clip, const MotionChecker& checker,
                         double margin) {
  const size_t keys = clip.times.size();
  KeyStates s;
  s.base = clip;
  s.original.resize(keys);
  for (size_t k = 0; k < keys; ++k)
    s.original[k] = k == 0 ? pose_from_rotations(skeleton, clip.rotation[k]) : pose_near(skeleton, clip.rotation[k], s.original[k - 1]);
  s.poses = s.original;
  s.change.assign(keys, VecX::Zero(skeleton.coordinate_count()));
  s.core.assign(keys, false);
  s.changed.assign(keys, false);
  s.locked.assign(keys, false);
  for (const size_t k : {size_t{0}, keys - 1})
    s.locked[k] = checker.energy().evaluate(s.original[k]).min_clearance >= margin;
  s.extra.assign(keys, 0.0);
  s.pairs.resize(keys);
  return s;
}

rig::KeyedMotion current_motion(const rig::Skeleton& skeleton, const KeyStates& s) {
  rig::KeyedMotion m = s.base;
  for (size_t k = 0; k < s.size(); ++k)
    if (s.changed[k]) m.rotation[k] = rotations_of(skeleton, s.poses[k]);
  return m;
}

Problems find_problems(const MotionChecker& checker, const KeyStates& s, const rig::KeyedMotion& motion,
                       double margin) {
  const size_t keys = s.size();
  Problems out;
  out.key.assign(keys, false);
  out.interval.assign(keys > 0 ? keys - 1 : 0, false);
  out.pairs.resize(keys);
  std::vector<double> clearance;
  for (size_t k = 0; k < keys; ++k) {
    checker.energy().evaluate(s.poses[k], &clearance);
    for (size_t p = 0; p < clearance.size(); ++p) {
      if (clearance[p] >= margin) continue;
      out.key[k] = out.any = true;
      out.pairs[k].insert(static_cast<int>(p));
    }
  }
  for (size_t k = 0; k + 1 < keys; ++k) {
    rig::KeyedMotion interval;
    interval.times = {motion.times[k], motion.times[k + 1]};
    interval.rotation = {motion.rotation[k], motion.rotation[k + 1]};
    interval.interpolation = motion.interpolation;
    const MotionCheck check = checker.check_keyed(interval, margin);
    if (check.intersection_free) continue;
    out.interval[k] = out.key[k] = out.key[k + 1] = out.any = true;
    out.pairs[k].insert(check.contact_pair);
  }
  return out;
}

bool subdivide(const rig::Skeleton& skeleton, const rig::KeyedMotion& clip, const Problems& problems, double dense,
               double finest, KeyStates& s) {
  // Walk from the end so that insertions do not shift the intervals still to visit.
  bool inserted = false;
  for (size_t k = problems.interval.size(); k-- > 0;) {
    if (!problems.interval[k]) continue;
    const double t0 = s.base.times[k], t1 = s.base.times[k + 1], length = t1 - t0;
    if (length > dense * (1.0 + kSpacingSlack)) {
      const int pieces = static_cast<int>(std::ceil(length / dense));
      for (int i = pieces - 1; i >= 1; --i) insert_key(skeleton, clip, k, t0 + length * i / pieces, s);
      inserted = true;
    } else if (length > 2.0 * finest && (s.locked[k] || s.locked[k + 1] || s.extra[k] > 0.0 || s.extra[k + 1] > 0.0)) {
      insert_key(skeleton, clip, k, 0.5 * (t0 + t1), s);
      inserted = true;
    }
  }
  return inserted;
}

double deviation(const rig::KeyedMotion& motion, const rig::KeyedMotion& clip, double ta, double tb) {
  double total = 0.0;
  for (int i = 0; i < kDeviationSamples; ++i) {
    const double t = ta + (tb - ta) * i / (kDeviationSamples - 1);
    const std::vector<Quat> a = sample_clip(motion, t), b = sample_clip(clip, t);
    for (size_t j = 0; j < a.size(); ++j) total += rig::rotation_angle_between(a[j], b[j]);
  }
  return total / kDeviationSamples;
}

VecX blended_change(const KeyStates& s, size_t k, double blend) {
  if (s.locked[k]) return VecX::Zero(s.change[k].size());
  if (s.core[k]) return s.change[k];
  const std::vector<double>& times = s.base.times;
  int left = -1, right = -1;
  for (int i = static_cast<int>(k) - 1; i >= 0 && left < 0; --i)
    if (s.core[i]) left = i;
  for (size_t i = k + 1; i < times.size() && right < 0; ++i)
    if (s.core[i]) right = static_cast<int>(i);
  const double t = times[k];
  const bool near_left = left >= 0 && t - times[left] < blend;
  const bool near_right = right >= 0 && times[right] - t < blend;
  if (near_left && near_right) {  // between two spans closer than two windows: ease from one to the other
    const double u = (t - times[left]) / (times[right] - times[left]);
    const double e = u * u * (3.0 - 2.0 * u);
    return (1.0 - e) * s.change[left] + e * s.change[right];
  }
  auto ease = [blend](double distance) { return 0.5 * (1.0 + std::cos(kPi * distance / blend)); };
  if (near_left) return ease(t - times[left]) * s.change[left];
  if (near_right) return ease(times[right] - t) * s.change[right];
  return VecX::Zero(s.change[k].size());
}

}  // namespace untangle::solver::repair_detail

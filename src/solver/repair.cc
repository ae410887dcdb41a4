#include "solver/repair.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "rig/euler.h"
#include "rig/forward_kinematics.h"
#include "solver/certify.h"
#include "solver/energy.h"
#include "solver/separate.h"

namespace untangle::solver {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Planted: near the clip's ground, still between neighbouring keys, for long enough to mean it.
constexpr double kPlantedHeight = 0.05;  // metres above the lowest extremity of the clip
constexpr double kPlantedDrift = 0.005;  // metres between neighbouring keys
constexpr int kPlantedKeys = 3;
// A key whose interval still comes too close is pushed out to margin + extra, extra doubling from
// this (in margins) each round.
constexpr double kFirstExtra = 1.0;
// A separation target no pair falls below: separation then only brings pins back.
constexpr double kNoClearanceAsked = -1e9;

VecX pose_of(const rig::Skeleton& skeleton, const std::vector<Quat>& local) {
  VecX q(skeleton.coordinate_count());
  for (int j = 0; j < skeleton.joint_count(); ++j)
    q.segment<3>(3 * j) = rig::coordinates_from_local_rotation(skeleton.joint(j), local[j]);
  return q;
}

std::vector<Quat> rotations_of(const rig::Skeleton& skeleton, const VecX& q) {
  std::vector<Quat> local(skeleton.joint_count());
  for (int j = 0; j < skeleton.joint_count(); ++j)
    local[j] = rig::local_rotation(skeleton.joint(j), q.segment<3>(3 * j));
  return local;
}

// Which keys are part of a problem, and which pairs were too close there.
struct Problems {
  std::vector<bool> key;
  std::vector<std::set<int>> pairs;  // per key
  bool any = false;
};

Problems find_problems(const MotionChecker& checker, const std::vector<VecX>& poses, const rig::KeyedMotion& motion,
                       double margin) {
  const size_t keys = poses.size();
  Problems out;
  out.key.assign(keys, false);
  out.pairs.resize(keys);
  std::vector<double> clearance;
  for (size_t k = 0; k < keys; ++k) {
    checker.energy().evaluate(poses[k], &clearance);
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
    out.key[k] = out.key[k + 1] = out.any = true;
    out.pairs[k].insert(check.contact_pair);
  }
  return out;
}

// The change of key k given the changes of the separated ("core") keys: its own inside a span,
// eased in from the neighbouring core keys within the blend window outside, zero beyond.
VecX blended_change(const std::vector<double>& times, const std::vector<bool>& core, const std::vector<VecX>& change,
                    size_t k, double blend) {
  if (core[k]) return change[k];
  int left = -1, right = -1;
  for (int i = static_cast<int>(k) - 1; i >= 0 && left < 0; --i)
    if (core[i]) left = i;
  for (size_t i = k + 1; i < times.size() && right < 0; ++i)
    if (core[i]) right = static_cast<int>(i);
  const double t = times[k];
  const bool near_left = left >= 0 && t - times[left] < blend;
  const bool near_right = right >= 0 && times[right] - t < blend;
  if (near_left && near_right) {  // between two spans closer than two windows: ease from one to the other
    const double u = (t - times[left]) / (times[right] - times[left]);
    const double s = u * u * (3.0 - 2.0 * u);
    return (1.0 - s) * change[left] + s * change[right];
  }
  auto ease = [blend](double distance) { return 0.5 * (1.0 + std::cos(kPi * distance / blend)); };
  if (near_left) return ease(t - times[left]) * change[left];
  if (near_right) return ease(times[right] - t) * change[right];
  return VecX::Zero(change[k].size());
}

std::vector<rig::Pin> pins_at(const rig::Skeleton& skeleton, const VecX& original, const std::vector<int>& joints) {
  const std::vector<Vec3> at = rig::joint_positions(skeleton, original);
  std::vector<rig::Pin> pins;
  for (const int j : joints) pins.push_back({j, at[j]});
  return pins;
}

// Per key, what the repair knows: the clip's pose, the pose now, its change, whether separation
// pushed it out ("core": the key is part of a span), whether its values differ from the clip, the
// extra clearance its separation aims for, and the pairs found too close there.
struct KeyStates {
  std::vector<VecX> original, poses, change;
  std::vector<bool> core, changed;
  std::vector<double> extra;
  std::vector<std::set<int>> pairs;
};

KeyStates initial_states(const rig::Skeleton& skeleton, const rig::KeyedMotion& clip) {
  const size_t keys = clip.times.size();
  KeyStates state;
  state.original.resize(keys);
  for (size_t k = 0; k < keys; ++k) state.original[k] = pose_of(skeleton, clip.rotation[k]);
  state.poses = state.original;
  state.change.assign(keys, VecX::Zero(skeleton.coordinate_count()));
  state.core.assign(keys, false);
  state.changed.assign(keys, false);
  state.extra.assign(keys, 0.0);
  state.pairs.resize(keys);
  return state;
}

// Spans: runs of core keys; each reports its changes over its blend windows too, and whether the
// repaired clip clears the margin from the key before it to the key after it.
std::vector<RepairSpan> report_spans(const MotionChecker& checker, const rig::KeyedMotion& clip,
                                     const rig::KeyedMotion& repaired, const KeyStates& state, double blend,
                                     double margin) {
  const rig::Skeleton& skeleton = checker.energy().skeleton();
  const size_t keys = clip.times.size();
  std::vector<RepairSpan> spans;
  for (size_t k = 0; k < keys;) {
    if (!state.core[k]) {
      ++k;
      continue;
    }
    size_t last = k;
    while (last + 1 < keys && state.core[last + 1]) ++last;
    RepairSpan span;
    span.begin = clip.times[k];
    span.end = clip.times[last];
    std::set<int> span_pairs;
    for (size_t i = k; i <= last; ++i) span_pairs.insert(state.pairs[i].begin(), state.pairs[i].end());
    span.pairs.assign(span_pairs.begin(), span_pairs.end());
    const size_t from = k > 0 ? k - 1 : k, to = last + 1 < keys ? last + 1 : last;
    for (size_t i = 0; i < keys; ++i) {
      if (!state.changed[i] || clip.times[i] < span.begin - blend || clip.times[i] > span.end + blend) continue;
      ++span.keys_changed;
      for (int j = 0; j < skeleton.joint_count(); ++j)
        span.max_joint_change = std::max(span.max_joint_change,
                                         rig::rotation_angle_between(clip.rotation[i][j], repaired.rotation[i][j]));
      const std::vector<Vec3> before = rig::joint_positions(skeleton, state.original[i]);
      const std::vector<Vec3> after = rig::joint_positions(skeleton, state.poses[i]);
      for (int j = 0; j < skeleton.joint_count(); ++j)
        span.max_displacement = std::max(span.max_displacement, (after[j] - before[j]).norm());
    }
    rig::KeyedMotion around;
    around.interpolation = clip.interpolation;
    for (size_t i = from; i <= to; ++i) {
      around.times.push_back(clip.times[i]);
      around.rotation.push_back(repaired.rotation[i]);
    }
    span.fixed = checker.check_keyed(around, margin).intersection_free;
    spans.push_back(span);
    k = last + 1;
  }
  return spans;
}

}  // namespace

std::vector<std::vector<int>> planted_joints(const rig::Skeleton& skeleton, const rig::KeyedMotion& motion) {
  const size_t keys = motion.times.size();
  std::vector<std::vector<int>> planted(keys);
  std::vector<int> extremities;
  for (int j = 1; j < skeleton.joint_count(); ++j) {
    const bool leaf = skeleton.children(j).empty();
    bool parent_of_leaf = false;
    for (const int c : skeleton.children(j)) parent_of_leaf = parent_of_leaf || skeleton.children(c).empty();
    if (leaf || parent_of_leaf) extremities.push_back(j);
  }
  std::vector<std::vector<Vec3>> at(keys);
  double ground = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < keys; ++k) {
    at[k] = rig::joint_positions(skeleton, pose_of(skeleton, motion.rotation[k]));
    for (const int j : extremities) ground = std::min(ground, at[k][j].y());
  }
  for (const int j : extremities) {
    // Runs of keys near the ground with the joint still from one key to the next.
    size_t run_start = 0;
    for (size_t k = 0; k <= keys; ++k) {
      const bool still = k < keys && at[k][j].y() < ground + kPlantedHeight &&
                         (k == run_start || (at[k][j] - at[k - 1][j]).norm() < kPlantedDrift);
      if (still) continue;
      if (k - run_start >= static_cast<size_t>(kPlantedKeys))
        for (size_t i = run_start; i < k; ++i) planted[i].push_back(j);
      run_start = k < keys && at[k][j].y() < ground + kPlantedHeight ? k : k + 1;
    }
  }
  return planted;
}

namespace {

// Per key, the joints held where the clip has them: its planted feet and the user's pins.
std::vector<std::vector<rig::Pin>> holds_per_key(const rig::Skeleton& skeleton, const rig::KeyedMotion& clip,
                                                 const std::vector<VecX>& original, const RepairOptions& options) {
  const size_t keys = clip.times.size();
  const std::vector<std::vector<int>> planted =
      options.hold_planted_feet ? planted_joints(skeleton, clip) : std::vector<std::vector<int>>(keys);
  std::vector<std::vector<rig::Pin>> holds(keys);
  for (size_t k = 0; k < keys; ++k) {
    std::vector<int> held = planted[k];
    held.insert(held.end(), options.pins.begin(), options.pins.end());
    holds[k] = pins_at(skeleton, original[k], held);
  }
  return holds;
}

}  // namespace

RepairResult repair_clip(const rig::Skeleton& skeleton, const rig::Body& body, const rig::KeyedMotion& clip,
                         const RepairOptions& options) {
  const size_t keys = clip.times.size();
  const MotionChecker checker(skeleton, body);
  KeyStates state = initial_states(skeleton, clip);

  RepairResult result;
  result.motion = clip;
  const double unit = std::max(options.margin, 1e-3);
  const std::vector<std::vector<rig::Pin>> holds = holds_per_key(skeleton, clip, state.original, options);
  auto held_at = [&](size_t k, double target) {
    SeparationOptions separation;
    separation.target = target;
    separation.pins = holds[k];
    return separation;
  };
  for (int round = 0; round < options.max_rounds; ++round) {
    const Problems problems = find_problems(checker, state.poses, result.motion, options.margin);
    if (!problems.any) break;
    for (size_t k = 0; k < keys; ++k) {
      if (!problems.key[k]) continue;
      state.pairs[k].insert(problems.pairs[k].begin(), problems.pairs[k].end());
      // A key already pushed out whose interval still comes close is pushed further.
      if (state.core[k]) state.extra[k] = state.extra[k] > 0.0 ? 2.0 * state.extra[k] : kFirstExtra * unit;
      state.core[k] = true;
      // From the previous key's change when that key was pushed out too: neighbouring keys leave
      // the other limb on the same side (two keys pushed out opposite ways would pass through
      // between them) and the change varies smoothly along the span.
      const VecX from = k > 0 && state.core[k - 1] ? VecX(state.original[k] + state.change[k - 1]) : state.poses[k];
      const SeparationResult s = separate(skeleton, body, from, held_at(k, options.margin + state.extra[k]));
      state.change[k] = s.pose - state.original[k];
    }
    for (size_t k = 0; k < keys; ++k) {
      VecX d = blended_change(clip.times, state.core, state.change, k, options.blend);
      state.changed[k] = d.squaredNorm() > 0.0;
      // An eased change holds pins only to first order: bring them back (no clearance asked).
      if (state.changed[k] && !state.core[k] && !holds[k].empty())
        d = separate(skeleton, body, state.original[k] + d, held_at(k, kNoClearanceAsked)).pose - state.original[k];
      state.poses[k] = state.original[k] + d;
      result.motion.rotation[k] = state.changed[k] ? rotations_of(skeleton, state.poses[k]) : clip.rotation[k];
    }
  }

  const MotionCheck final_check = checker.check_keyed(result.motion, options.margin);
  result.clean = final_check.intersection_free;
  result.min_clearance = final_check.min_clearance;
  result.spans = report_spans(checker, clip, result.motion, state, options.blend, options.margin);
  return result;
}

}  // namespace untangle::solver

#include "solver/repair.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "rig/euler.h"
#include "rig/forward_kinematics.h"
#include "rig/up_axis.h"
#include "solver/certify.h"
#include "solver/energy.h"
#include "solver/repair_keys.h"
#include "solver/separate.h"

namespace untangle::solver {

namespace {

using namespace repair_detail;

// Planted: near the clip's ground, still between neighbouring keys, for long enough to mean it.
constexpr double kPlantedHeight = 0.05;  // metres above the lowest extremity of the clip
constexpr double kPlantedSpeed = 0.15;   // m/s between neighbouring keys (5 mm a frame at 30 fps)
constexpr double kPlantedTime = 0.1;     // seconds the joint must rest to count as planted
// A key whose interval still comes too close is pushed out to margin + extra, extra doubling from
// this (in margins) each round.
constexpr double kFirstExtra = 1.0;
// Keys are inserted into failing intervals down to kDenseSpacing, then halved down to this where a
// fixed key bounds them (seconds).
constexpr double kFinestSpacing = 1.0 / 480.0;
// The extra clearance grows in steps of the margin, or of this for tiny margins (metres).
constexpr double kExtraUnitFloor = 1e-3;
// A planted joint counts as held at one spot over a span when it moves less than this (metres).
constexpr double kSamePlace = 1e-3;
// A separation target no pair falls below: separation then only brings pins back.
constexpr double kNoClearanceAsked = -1e9;

std::vector<rig::Pin> pins_at(const rig::Skeleton& skeleton, const VecX& original, const std::vector<int>& joints) {
  const std::vector<Vec3> at = rig::joint_positions(skeleton, original);
  std::vector<rig::Pin> pins;
  for (const int j : joints) pins.push_back({j, at[j]});
  return pins;
}

// Spans: runs of core keys, each with its pairs and whether the repaired clip is intersection-free
// from the key before it to the key after it (what it changed is read from the clip as written,
// report_change).
std::vector<RepairSpan> report_spans(const MotionChecker& checker, const KeyStates& state,
                                     const rig::KeyedMotion& repaired, std::vector<std::pair<size_t, size_t>>& ranges) {
  const std::vector<double>& times = state.base.times;
  const size_t keys = state.size();
  std::vector<RepairSpan> spans;
  for (size_t k = 0; k < keys;) {
    if (!state.core[k]) {
      ++k;
      continue;
    }
    size_t last = k;
    while (last + 1 < keys && state.core[last + 1]) ++last;
    RepairSpan span;
    span.begin = times[k];
    span.end = times[last];
    std::set<int> span_pairs;
    for (size_t i = k; i <= last; ++i) span_pairs.insert(state.pairs[i].begin(), state.pairs[i].end());
    span.pairs.assign(span_pairs.begin(), span_pairs.end());
    rig::KeyedMotion around;
    around.interpolation = repaired.interpolation;
    for (size_t i = k > 0 ? k - 1 : k; i <= std::min(last + 1, keys - 1); ++i) {
      around.times.push_back(times[i]);
      around.rotation.push_back(repaired.rotation[i]);
    }
    span.fixed = checker.check_keyed(around, 0.0).intersection_free;
    spans.push_back(span);
    ranges.emplace_back(k, last);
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
  // Heights along the character's own up axis: glTF is y up, a take from a z-up tool is not.
  const Vec3 up = rig::up_axis(skeleton);
  std::vector<std::vector<Vec3>> at(keys);
  double ground = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < keys; ++k) {
    at[k] = rig::joint_positions(skeleton, pose_from_rotations(skeleton, motion.rotation[k]));
    for (const int j : extremities) ground = std::min(ground, at[k][j].dot(up));
  }
  for (const int j : extremities) {
    // Runs of keys near the ground with the joint still from one key to the next (by speed, so
    // that denser keys do not make a sliding foot look planted).
    size_t run_start = 0;
    for (size_t k = 0; k <= keys; ++k) {
      const bool still =
          k < keys && at[k][j].dot(up) < ground + kPlantedHeight &&
          (k == run_start ||
           (at[k][j] - at[k - 1][j]).norm() < kPlantedSpeed * (motion.times[k] - motion.times[k - 1]));
      if (still) continue;
      if (k > run_start && motion.times[k - 1] - motion.times[run_start] >= kPlantedTime)
        for (size_t i = run_start; i < k; ++i) planted[i].push_back(j);
      run_start = k < keys && at[k][j].dot(up) < ground + kPlantedHeight ? k : k + 1;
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

// The joints held at every key from a to b, at one spot: pins a route from key a to key b can keep.
// False when some key of the range holds a joint that is not held so throughout (a foot that
// plants or lifts inside it): no single route holds that.
bool common_holds(const std::vector<std::vector<rig::Pin>>& holds, size_t a, size_t b, std::vector<rig::Pin>& out) {
  out.clear();
  for (const rig::Pin& pin : holds[a]) {
    bool throughout = true;
    for (size_t k = a + 1; k <= b && throughout; ++k)
      throughout = std::any_of(holds[k].begin(), holds[k].end(), [&](const rig::Pin& other) {
        return other.joint == pin.joint && (other.target - pin.target).norm() <= kSamePlace;
      });
    if (throughout) out.push_back(pin);
  }
  for (size_t k = a; k <= b; ++k)
    for (const rig::Pin& pin : holds[k])
      if (std::none_of(out.begin(), out.end(), [&](const rig::Pin& kept) { return kept.joint == pin.joint; }))
        return false;
  return true;
}

// Per key of `motion` (the repaired clip, with keys the repair inserted), the joints held there
// where the clip has them at that instant: the planted feet of the clip's keys around it and the
// user's pins.
std::vector<std::vector<rig::Pin>> holds_at(const rig::Skeleton& skeleton, const rig::KeyedMotion& clip,
                                            const rig::KeyedMotion& motion, const RepairOptions& options) {
  const std::vector<std::vector<int>> planted = options.hold_planted_feet
                                                    ? planted_joints(skeleton, clip)
                                                    : std::vector<std::vector<int>>(clip.times.size());
  std::vector<std::vector<rig::Pin>> holds(motion.times.size());
  for (size_t i = 0; i < motion.times.size(); ++i) {
    const double t = motion.times[i];
    const auto after = std::upper_bound(clip.times.begin(), clip.times.end(), t);
    const size_t k = after == clip.times.begin() ? 0 : static_cast<size_t>(after - clip.times.begin()) - 1;
    std::set<int> joints(planted[k].begin(), planted[k].end());
    if (t > clip.times[k] && k + 1 < planted.size()) joints.insert(planted[k + 1].begin(), planted[k + 1].end());
    joints.insert(options.pins.begin(), options.pins.end());
    holds[i] = pins_at(skeleton, pose_from_rotations(skeleton, sample_clip(clip, t)),
                       std::vector<int>(joints.begin(), joints.end()));
  }
  return holds;
}

// A span pushing out could not clear, or cleared by straying further than a route around would,
// takes the route (from the last span, so that the key indices of the earlier ones stay put); its
// window grows to the route's keys. A route is smoothed as it is judged (reroute_span): `smoothed`
// marks the spans whose whole window it covers, which smooth_and_measure then leaves as they are.
void reroute_spans(const rig::Skeleton& skeleton, const rig::Body& body, const rig::KeyedMotion& clip,
                   const RepairOptions& options, const std::vector<std::vector<rig::Pin>>& holds,
                   const std::vector<std::pair<size_t, size_t>>& ranges, std::vector<std::pair<double, double>>& windows,
                   std::vector<char>& smoothed, RepairResult& result) {
  for (size_t i = result.spans.size(); i-- > 0;) {
    RepairSpan& span = result.spans[i];
    const auto [first, last] = ranges[i];
    const std::vector<double>& times = result.motion.times;
    if (first == 0 || last + 1 >= times.size()) continue;
    // The route spans the span's blend windows when it can: from and to keys pushing out did not
    // change, so that no eased-in push is left on either side of it. Else just the span.
    size_t a = first - 1, b = last + 1;
    while (a > 0 && times[a] > span.begin - options.blend) --a;
    while (b + 1 < times.size() && times[b] < span.end + options.blend) ++b;
    std::vector<rig::Pin> pins;
    rig::KeyedMotion rerouted = result.motion;
    Reroute reroute;
    if (common_holds(holds, a, b, pins))
      reroute = reroute_span(skeleton, body, clip, a, b, options.margin, pins, options.smooth, rerouted);
    if (!reroute.ok && (a != first - 1 || b != last + 1)) {
      a = first - 1;
      b = last + 1;
      if (common_holds(holds, a, b, pins)) reroute = reroute_span(skeleton, body, clip, a, b, options.margin, pins, options.smooth, rerouted);
    }
    if (!reroute.ok) continue;
    const double ta = times[a], tb = times[b];
    if (span.fixed && deviation(rerouted, clip, ta, tb) >= deviation(result.motion, clip, ta, tb)) continue;
    result.motion = std::move(rerouted);
    smoothed[i] = options.smooth && ta <= windows[i].first && tb >= windows[i].second;
    windows[i] = {std::min(windows[i].first, ta), std::max(windows[i].second, tb)};
    span.fixed = true;
    span.rerouted = true;
  }
}

// The clip's rotations at instant t as repair started from them: a key's own where t is one of
// `base`'s key times (the clip's keys, and those repair inserted by sampling it), else the clip as
// glTF plays it. (Sampling at a key's own time would slerp by 0, not always to the key's bits.)
std::vector<Quat> clip_at(const rig::KeyedMotion& clip, const rig::KeyedMotion& base, double t) {
  const auto at = std::lower_bound(base.times.begin(), base.times.end(), t);
  if (at != base.times.end() && *at == t) return base.rotation[at - base.times.begin()];
  return sample_clip(clip, t);
}

// What the written clip changed over [ta, tb], key by key against the clip at the same instant:
// the keys that differ, the largest change of one joint's rotation, the largest move of a joint.
void report_change(const rig::Skeleton& skeleton, const rig::KeyedMotion& clip, const rig::KeyedMotion& base,
                   const rig::KeyedMotion& repaired, double ta, double tb, RepairSpan& span) {
  rig::JointFrames before, after;
  for (size_t k = 0; k < repaired.times.size(); ++k) {
    if (repaired.times[k] < ta || repaired.times[k] > tb) continue;
    const std::vector<Quat> reference = clip_at(clip, base, repaired.times[k]);
    const std::vector<Quat>& keyed = repaired.rotation[k];
    bool changed = false;
    for (size_t j = 0; j < keyed.size() && !changed; ++j) changed = keyed[j].coeffs() != reference[j].coeffs();
    if (!changed) continue;
    ++span.keys_changed;
    for (size_t j = 0; j < keyed.size(); ++j)
      span.max_joint_change = std::max(span.max_joint_change, rig::rotation_angle_between(reference[j], keyed[j]));
    rig::frames_from_rotations(skeleton, reference, nullptr, before);
    rig::frames_from_rotations(skeleton, keyed, nullptr, after);
    for (size_t j = 0; j < before.position.size(); ++j)
      span.max_displacement = std::max(span.max_displacement, (after.position[j] - before.position[j]).norm());
  }
}

// Pushing out works key by key; the change it leaves is smoothed where it stays clear (a route
// was, as it was judged: `smoothed`), then each span's window is read as written: what it changed
// (report_change) and how smoothly it plays before and after (clip_smoothness.h).
void smooth_and_measure(const rig::Skeleton& skeleton, const MotionChecker& checker, const rig::KeyedMotion& clip,
                        const rig::KeyedMotion& base, const RepairOptions& options,
                        const std::vector<std::pair<double, double>>& windows, const std::vector<char>& smoothed,
                        RepairResult& result) {
  const std::vector<std::vector<rig::Pin>> holds = holds_at(skeleton, clip, result.motion, options);
  for (size_t i = 0; i < windows.size(); ++i)
    if (options.smooth && !smoothed[i])
      smooth_change(skeleton, checker, clip, windows[i].first, windows[i].second, options.margin, holds, result.motion);
  for (size_t i = 0; i < result.spans.size(); ++i) {
    report_change(skeleton, clip, base, result.motion, windows[i].first, windows[i].second, result.spans[i]);
    result.spans[i].smoothness_before = measure_smoothness(clip, windows[i].first, windows[i].second);
    result.spans[i].smoothness_after = measure_smoothness(result.motion, windows[i].first, windows[i].second);
  }
}

}  // namespace

RepairResult repair_clip(const rig::Skeleton& skeleton, const rig::Body& body, const rig::KeyedMotion& clip,
                         const RepairOptions& options) {
  RepairResult result;
  result.motion = clip;
  if (clip.times.empty()) {
    result.clean = true;
    return result;
  }
  const MotionChecker checker(skeleton, body);
  KeyStates state = initial_states(skeleton, clip, checker, options.margin);
  const double unit = std::max(options.margin, kExtraUnitFloor);
  std::vector<std::vector<rig::Pin>> holds = holds_per_key(skeleton, state.base, state.original, options);
  auto held_at = [&](size_t k, double target) {
    SeparationOptions separation;
    separation.target = target;
    separation.pins = holds[k];
    return separation;
  };
  for (int round = 0; round < options.max_rounds; ++round) {
    if (options.progress && !options.progress(double(round) / options.max_rounds)) break;
    const Problems problems = find_problems(checker, state, result.motion, options.margin);
    if (!problems.any) break;
    // Long failing intervals get keys first, so that the change has room to ease in and out.
    if (subdivide(skeleton, clip, problems, kDenseSpacing, kFinestSpacing, state)) {
      holds = holds_per_key(skeleton, state.base, state.original, options);
      result.motion = current_motion(skeleton, state);
      continue;
    }
    for (size_t k = 0; k < state.size(); ++k) {
      if (!problems.key[k] || state.locked[k]) continue;
      state.pairs[k].insert(problems.pairs[k].begin(), problems.pairs[k].end());
      // A key already pushed out whose interval still comes close is pushed further.
      if (state.core[k]) state.extra[k] = state.extra[k] > 0.0 ? 2.0 * state.extra[k] : kFirstExtra * unit;
      state.core[k] = true;
      // From the previous key's change when that key was pushed out too: neighbouring keys leave
      // the other limb on the same side (two keys pushed out opposite ways would pass through
      // between them) and the change varies smoothly along the span.
      const VecX from = k > 0 && state.core[k - 1] ? VecX(state.original[k] + state.change[k - 1]) : state.poses[k];
      const SeparationResult sep = separate(skeleton, body, from, held_at(k, options.margin + state.extra[k]));
      state.change[k] = sep.pose - state.original[k];
    }
    for (size_t k = 0; k < state.size(); ++k) {
      VecX d = blended_change(state, k, options.blend);
      state.changed[k] = d.squaredNorm() > 0.0;
      // An eased change holds pins only to first order: bring them back (no clearance asked).
      if (state.changed[k] && !state.core[k] && !holds[k].empty())
        d = separate(skeleton, body, state.original[k] + d, held_at(k, kNoClearanceAsked)).pose - state.original[k];
      state.poses[k] = state.original[k] + d;
    }
    result.motion = current_motion(skeleton, state);
  }

  std::vector<std::pair<size_t, size_t>> ranges;
  result.spans = report_spans(checker, state, result.motion, ranges);
  // The instants each span's change reaches: the span and its blend windows, within the clip.
  std::vector<std::pair<double, double>> windows;
  for (const RepairSpan& span : result.spans)
    windows.emplace_back(std::max(clip.times.front(), span.begin - options.blend),
                         std::min(clip.times.back(), span.end + options.blend));
  std::vector<char> smoothed(windows.size(), 0);
  reroute_spans(skeleton, body, clip, options, holds, ranges, windows, smoothed, result);
  smooth_and_measure(skeleton, checker, clip, state.base, options, windows, smoothed, result);
  const MotionCheck final_check = checker.check_keyed(result.motion, 0.0);
  result.clean = final_check.intersection_free;
  result.min_clearance = final_check.min_clearance;
  return result;
}

}  // namespace untangle::solver

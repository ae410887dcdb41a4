#pragma once
// Repairing a clip: the closest intersection-free version of a keyed motion in which limbs pass
// through each other (a retargeted take, a blocking pass, a slerp between two key poses).
//
// 1. Problem spans: keys whose clearance, or whose interval to the next key (checked at every
//    instant, certify.h), comes closer than the margin; consecutive ones form a span.
// 2. Each key of a span is pushed out by separation (separate.h): the smallest joint change that
//    clears every pair, with planted feet and the user's pinned joints held where the clip has them.
// 3. The change is blended out over a window on either side of the span (a cosine ease), so that
//    nothing pops; keys outside spans and windows keep their values exactly.
// 4. The whole clip is checked again at every instant. An interval that still comes too close gets
//    keys inserted (sampled from the clip: sparse keys, a slerp between two poses, leave the change
//    no room otherwise), or its keys are pushed further (a larger target); a few rounds at most.
//    A clear first or last key never changes: the clip starts and ends where it did.
// 5. A span that still fails, or that pushing out cleared by straying further from the clip than a
//    route around would, is one where the clip takes a limb through the body to the other side:
//    no push brings it back the way it came and still arrives. Its keys, and its blend windows'
//    where it can, are replaced by a clear route between the keys around them (the solver's
//    interpolation), timed like them and pulled toward the clip smoothly (joint by joint, then by a
//    fraction smooth in time) as far as it stays clear and turns no sharper than the clip. What is
//    left is reported.
#include <functional>
#include <string>
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/motion.h"
#include "rig/skeleton.h"
#include "solver/clip_smoothness.h"

namespace untangle::solver {

struct RepairOptions {
  // Metres: spans are where pairs come closer than this, and pushing out aims for it. A route
  // around is kept as clear as it can be, at least intersection-free.
  double margin = 0.002;
  double blend = 0.25;     // seconds over which a span's change fades in and out
  std::vector<int> pins;   // joints held where the clip has them, at every key
  bool hold_planted_feet = true;  // joints that rest on the clip's ground are held (planted_joints)
  int max_rounds = 16;
  // The change pushing out and routing leave is smoothed where it stays clear (repair_keys.h,
  // smooth_change); off, for comparing, the keys keep what each got on its own.
  bool smooth = true;
  // Asked before each round with the fraction of max_rounds done (a clip usually settles sooner);
  // false stops the rounds there and the result so far is checked and reported. For the editor's
  // progress bar and Cancel; unset, repair runs to the end.
  std::function<bool(double fraction)> progress;
};

struct RepairSpan {
  double begin = 0.0, end = 0.0;  // seconds: the first and last key of the span
  std::vector<int> pairs;          // indices into Body::pairs that came too close in it
  int keys_changed = 0;            // keys of the span and its blend windows whose values changed
  double max_joint_change = 0.0;   // radians: the largest change of one joint's local rotation
  double max_displacement = 0.0;   // metres: the largest move of a joint's world position
  bool fixed = false;              // every instant of the span is intersection-free after repair
  bool rerouted = false;           // pushing out could not clear it: its keys follow a route around
  // How smoothly the clip plays over the span and its blend windows (the route's keys for a
  // rerouted span) before repair and after (clip_smoothness.h): repair aims to add no corner
  // sharper than the original's and no jitter.
  ClipSmoothness smoothness_before, smoothness_after;
};

struct RepairResult {
  // The clip's times plus any keys inserted into intervals that came too close; keys outside spans
  // and their windows keep the clip's values, and a clear first and last key stay as they were.
  rig::KeyedMotion motion;
  std::vector<RepairSpan> spans;
  bool clean = false;            // the whole result is intersection-free at every instant

  double min_clearance = 0.0;    // metres, over every instant of the result
};

// Joints that stand on the clip's ground: extremities (joints without children, and their parents)
// within kPlantedHeight of the lowest such point over the clip, heights taken along the
// character's up axis (rig/up_axis.h: y for glTF, z for a take from a z-up tool), that stay still
// (slower than kPlantedSpeed between neighbouring keys) for at least kPlantedTime. Returns per key
// the joints planted then.
std::vector<std::vector<int>> planted_joints(const rig::Skeleton& skeleton, const rig::KeyedMotion& motion);

RepairResult repair_clip(const rig::Skeleton& skeleton, const rig::Body& body, const rig::KeyedMotion& clip,
                         const RepairOptions& options = {});

}  // namespace untangle::solver

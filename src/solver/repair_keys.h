#pragma once
// PRIVATE to clip repair (repair.cc): the keys repair works on and what it knows about each.
#include <set>
#include <vector>

#include "core/types.h"
#include "rig/motion.h"
#include "rig/pin.h"
#include "rig/skeleton.h"
#include "solver/certify.h"

namespace untangle::solver::repair_detail {

// Per key: the clip's pose there ("original": at a key the repair inserted, the clip as glTF plays
// it), the pose now and its change, whether separation pushed it out ("core": part of a span),
// whether its values differ from the clip's, whether it may not change (a clear first or last key:
// a clip starts and ends where it did), the extra clearance its separation aims for, and the pairs
// found too close there.
struct KeyStates {
  rig::KeyedMotion base;  // the clip's rotations at every key, inserted ones included
  std::vector<VecX> original, poses, change;
  std::vector<bool> core, changed, locked;
  std::vector<double> extra;
  std::vector<std::set<int>> pairs;
  size_t size() const { return base.times.size(); }
};

// Keys where the clip penetrates or an interval comes closer than the margin.
struct Problems {
  std::vector<bool> key;       // per key
  std::vector<bool> interval;  // per interval k -> k + 1
  std::vector<std::set<int>> pairs;  // per key
  bool any = false;
};

VecX pose_of(const rig::Skeleton& skeleton, const std::vector<Quat>& local);
std::vector<Quat> rotations_of(const rig::Skeleton& skeleton, const VecX& q);

KeyStates initial_states(const rig::Skeleton& skeleton, const rig::KeyedMotion& clip, const MotionChecker& checker,
                         double margin);

// The repaired clip as it stands: the clip's own values where nothing changed.
rig::KeyedMotion current_motion(const rig::Skeleton& skeleton, const KeyStates& state);

Problems find_problems(const MotionChecker& checker, const KeyStates& state, const rig::KeyedMotion& motion,
                       double margin);

// Inserts keys into failing intervals: down to `dense` seconds apart where an interval is longer,
// and a midpoint (down to `finest`) where a locked key or a key already pushed further than once
// bounds it. The new keys sample the clip and carry their neighbours' change. Returns whether any
// key was inserted.
bool subdivide(const rig::Skeleton& skeleton, const rig::KeyedMotion& clip, const Problems& problems, double dense,
               double finest, KeyStates& state);

// The change of key k given the changes of the core keys: its own inside a span, eased in from the
// neighbouring core keys within the blend window outside, zero beyond and at locked keys.
VecX blended_change(const KeyStates& state, size_t k, double blend);

}  // namespace untangle::solver::repair_detail

#pragma once
// PRIVATE to clip repair (repair.cc): the keys repair works on and what it knows about each.
#include <functional>
#include <set>
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/motion.h"
#include "rig/pin.h"
#include "rig/skeleton.h"
#include "solver/certify.h"
#include "solver/clip_smoothness.h"
#include "solver/key_pose.h"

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

// The coordinates of `local` nearest `reference`, joint by joint: each rotation has two Euler
// triples (euler.h), and a clip's keys must agree on which, or a locked axis would read 0 at one
// key and 180 degrees at the next and the solver could not move between them.
VecX pose_near(const rig::Skeleton& skeleton, const std::vector<Quat>& local, const VecX& reference);
std::vector<Quat> rotations_of(const rig::Skeleton& skeleton, const VecX& q);
// Whether q's free coordinates are inside their limits (as clamp_to_limits reads them), up to the
// rounding of a key stored as floats.
bool within_limits(const rig::Skeleton& skeleton, const VecX& q);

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

// How far `motion` strays from `clip` over [ta, tb]: the mean, over evenly spaced instants, of the
// summed joint rotation angles between the two (radians).
double deviation(const rig::KeyedMotion& motion, const rig::KeyedMotion& clip, double ta, double tb);

// Seconds: repair's keys are at least this dense where it changes the clip (a clip's frames at 30 fps).
constexpr double kDenseSpacing = 1.0 / 30.0;
// Key times are rounded: an interval this fraction longer than kDenseSpacing is not split for it.
constexpr double kSpacingSlack = 1e-6;

// Pulled or smoothed keys keep pinned joints within this of their spots (metres).
constexpr double kPinHold = 1e-3;

// Whether keys first..last of the keys (times, rotations) and the intervals on either side of
// each keep every pair at least `margin` apart (checked at every instant, certify.h).
bool clear_between(const MotionChecker& checker, const std::vector<double>& times,
                   const std::vector<std::vector<Quat>>& rotations, size_t first, size_t last,
                   rig::KeyInterpolation interpolation, double margin);
// The same for the one key k.
inline bool clear_around(const MotionChecker& checker, const std::vector<double>& times,
                         const std::vector<std::vector<Quat>>& rotations, size_t k,
                         rig::KeyInterpolation interpolation, double margin) {
  return clear_between(checker, times, rotations, k, k, interpolation, margin);
}

// A corner may read this fraction above its bound (rounding).
constexpr double kCornerRounding = 1e-9;

// Whether a move left the motion no rougher where it moved it, `before` and `after` read on the
// same instants (clip_smoothness.h): no corner sharper than the clip's (`clip`, its sharpest) or
// than before, no back-and-forth larger than the clip's or than before (a corner as large as the
// clip's own stop, taken back within a twelfth of a second, is a hitch: on bench slerp 0 the left
// arm slowed from 5.3 to 0.5 rad/s and sped up again in 0.1 s), and, counting jitter, no more of
// it than the clip or the motion before had there.
// Pulling and smoothing key by key, each move as far as contact lets it, otherwise leaves cliffs
// where one key could follow and its neighbour could not.
bool no_rougher(const ClipSmoothness& before, const ClipSmoothness& after, const ClipSmoothness& clip,
                bool count_jitter);

// Smooths the change `motion` makes to `clip` over the keys strictly inside (ta, tb), the first
// and last key of `motion` excepted (clip_smoothness.h says what smooth means). Each pass moves
// every such key's change toward the change its neighbours' make at its instant (which zeroes the
// jump of the change's velocity there: no corner, no wobble added) as far as the key and its two
// intervals stay `margin` clear and its held joints (`holds`, per key of `motion`: where the clip
// has them) stay within kPinHold, or as close as they were; then blocks of neighbouring keys move
// together toward the straight change between the keys on either side, by the same rules and
// adding no jitter. Keys that stay put keep their values.
void smooth_change(const rig::Skeleton& skeleton, const MotionChecker& checker, const rig::KeyedMotion& clip,
                   double ta, double tb, double margin, const std::vector<std::vector<rig::Pin>>& holds,
                   rig::KeyedMotion& motion);

// Whether pose q may stand at key i (its held joints where the clip has them).
using KeyHold = std::function<bool(size_t i, const VecX& q)>;

// Pulls keys 1..n-2 of `keys` (its first and last stay) toward the clip at their instants, as far
// as they and their intervals stay `margin` clear, `held` and the joints' limits keep, and no
// move turns sharper than the clip or adds jitter where it moves them (no_rougher): first joint by
// joint over all the keys, by one fraction at every key; then all joints by a fraction smooth in
// time (repair_pull.cc). `poses` are the keys' coordinates, kept in step.
void pull_toward_clip(const rig::Skeleton& skeleton, const MotionChecker& checker, const rig::KeyedMotion& clip,
                      double margin, const KeyHold& held, std::vector<VecX>& poses, rig::KeyedMotion& keys);

// Whether a route replaced one span's keys when pushing out could not clear it.
struct Reroute {
  bool ok = false;
};

// For a span that pushing out cannot clear (a limb that the clip takes through the body to the
// other side cannot be pushed back the way it came and still arrive): replaces the keys strictly
// between keys a and b of `motion` by a clear route from key a's pose to key b's (the solver's
// interpolation on capsules grown by half the margin, smoothed), timed over the same interval and
// keyed at least kDenseSpacing apart, then pulls it toward the clip as far as it stays clear and
// no rougher (pull_toward_clip), so the result strays as little as the route allows.
// `pins` hold along the whole route. Key a and key b must be clear; `motion` is left as it was
// when no route is found.
// With `smooth`, the route comes back smoothed (smooth_change, `pins` held at every key), as
// repair would smooth it: its timing is chosen by how that plays.
Reroute reroute_span(const rig::Skeleton& skeleton, const rig::Body& body, const rig::KeyedMotion& clip, size_t a,
                     size_t b, double margin, const std::vector<rig::Pin>& pins, bool smooth, rig::KeyedMotion& motion);

}  // namespace untangle::solver::repair_detail

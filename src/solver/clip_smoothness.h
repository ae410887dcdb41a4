#pragma once
// How smoothly a keyed clip plays: the one measure repair is held to ("as smooth as the original:
// no new corner sharper than the original's, no jitter"), so that the solver, the CLI's report and
// the tests read the same figures.
//
// The clip is sampled as glTF plays it (slerp or hold between keys, held before its first key and
// after its last) at kSmoothnessRate instants a second, the same instants for any two clips
// compared, whatever their keys; and the grid is read at kGridPhases phases (shifted by a fraction
// of a sample each time), the corner and the back-and-forth the worst of them, so that they do not
// depend on where the samples fall among the keys. Per joint, w_i = log(R_i^-1 R_i+1) / h is its angular velocity
// over sample i (its own frame), and a_i = w_i - w_i-1 the change of that velocity at sample i:
// - a corner is where the velocity jumps: sharpest_corner is the largest change of any joint's
//   velocity over one or two samples (|a_i| or |a_i + a_i+1|, rad/s), so that a key falling between
//   two samples shows its whole jump. A clip keyed at 30 fps turns a little at every key; a pop
//   turns by its whole jump in speed.
// - jitter is the velocity changing back and forth: per joint, the times a_i points against the
//   joint's previous velocity change (an angle over 90 degrees) and is of like size to it
//   (kJitterComparable), counting only changes larger than kJitterFloor (a sway reverses twice a
//   period, a limb swinging round a curve never; a clip that wobbles around its path reverses at
//   nearly every key).
// - back_and_forth is how far a joint's velocity strays and comes back within kBackAndForthWindow:
//   over every in = v_i - v_i-k and out = v_i+k - v_i (k samples, both within half the window
//   either side), the largest part of one taken back by the other, -in.out / max(|in|, |out|): the
//   smaller of the two where they point straight back, less as they turn apart, none at a right
//   angle. (Counting the smaller whole wherever they pointed more than 90 degrees apart flipped a
//   reading between nothing and all at that angle: one repaired clip read 0.02-0.19 rad/s by the
//   grid's phase, and 0.01 at every phase as the part taken back.) A limb that checks for a moment
//   and goes on, or a wobble, strays by its whole change of speed; a stop and a start half a second
//   apart, a slerp, or a route bending round an obstacle over tenths of a second hardly at all.
//   (Jitter counts the stop as a reversal like the hitch; the corner is as large for both.)
#include <vector>

#include "core/types.h"
#include "rig/motion.h"

namespace untangle::solver {

constexpr double kSmoothnessRate = 120.0;  // samples per second: finer than any display's frames
// The grid's sample instants fall anywhere among a clip's keys, and a key's kink reads by which
// pair of samples it falls between: read at one phase, the six bench slerps' repairs (keyed every
// 8 ms) had back-and-forth of 0.04-0.22 rad/s where sixteen phases found 0.10-0.64, and slerp 3's
// repair turned sharper than the slerp (2.69 against 2.43 rad/s) at phases the one did not see.
// The sharpest corner and the back-and-forth are the worst of kGridPhases phases a quarter sample
// apart (the repair of a clip is held to that, so it cannot hide a kink between the samples);
// jitter, a count, is read at the grid's own phase.
constexpr int kGridPhases = 4;
constexpr double kJitterFloor = 0.02;      // rad/s: velocity changes below this are noise, not jitter
// A reversal is back and forth only between changes of like size: the smaller at least this
// fraction of the larger. A limb's gentle curve beside a kink points against the kink (0.02 rad/s
// against 1.1 on a repaired swing, a fiftieth); a wobble on a sway alternates 0.2 and 1.0.
constexpr double kJitterComparable = 0.1;
// Seconds: changes of velocity taken back faster than this are one back-and-forth. Faster than the
// 6 Hz below which biomechanics keeps human motion when it filters motion capture.
constexpr double kBackAndForthWindow = 1.0 / 12.0;

// One joint's part of a ClipSmoothness: its sharpest corner squared (rad/s squared), its jitter
// and its back-and-forth.
struct JointSmoothness {
  double corner_squared = 0.0;
  int jitter = 0;
  double back_and_forth = 0.0;
};

struct ClipSmoothness {
  double sharpest_corner = 0.0;  // rad/s: the largest change of one joint's angular velocity between samples
  int jitter = 0;                // reversals of joints' velocity changes (summed over joints)
  double back_and_forth = 0.0;   // rad/s: the most a joint's velocity strays and comes back within kBackAndForthWindow
};

// Over [ta, tb] plus one sample either side (so a velocity that jumps at ta or tb counts).
// floor  rad/s: velocity changes that count as jitter are larger than this.
ClipSmoothness measure_smoothness(const rig::KeyedMotion& clip, double ta, double tb, double floor = kJitterFloor);

// The instants measure_smoothness samples over [ta, tb]: ta + i h for i from -1 to pieces + 1.
struct SmoothnessGrid {
  double ta = 0.0, h = 1.0 / kSmoothnessRate;
  int pieces = 1;
};
SmoothnessGrid smoothness_grid(double ta, double tb);

// The measure on the grid's samples near [t0, t1] only (from a little before t0 to a little after t1):
// what a solver moving the keys of [t0, t1] can change of measure_smoothness over the grid's
// span, read on the same instants. For comparing a move's before and after.
ClipSmoothness measure_smoothness_near(const rig::KeyedMotion& clip, const SmoothnessGrid& grid, double t0, double t1,
                                       double floor = kJitterFloor);

// measure_smoothness_near kept sampled, for a solver that tries several moves of the same keys:
// after keys strictly inside (t0, t1) have moved, remeasure samples again only the instants
// inside (outside them the motion is as it was), with the same figures as a fresh measure.
class NearSmoothness {
 public:
  NearSmoothness(const SmoothnessGrid& grid, double t0, double t1, double floor = kJitterFloor);
  ClipSmoothness measure(const rig::KeyedMotion& motion);
  ClipSmoothness remeasure(const rig::KeyedMotion& motion);

 private:
  SmoothnessGrid grid_;
  double t0_, t1_, floor_;
  int first_ = 0, last_ = 0;                  // the grid's samples read
  double instant(size_t i) const;             // the time of at_[i]
  std::vector<std::vector<Quat>> at_;         // per instant, kGridPhases a sample: every joint's rotation
  std::vector<std::vector<Vec3>> velocity_;   // per instant but the last sample's: every joint's velocity over a sample
  std::vector<JointSmoothness> joints_;       // per joint, of at_
  std::vector<Vec3> scratch_;                 // one joint's velocities
};

// The clip's local rotations at time t, as glTF plays it (slerp or hold between keys).
std::vector<Quat> sample_clip(const rig::KeyedMotion& clip, double t);

}  // namespace untangle::solver

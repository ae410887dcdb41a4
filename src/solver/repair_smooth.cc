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
// Then blocks of this many neighbouring keys move together, for at most kBlockRounds rounds (see
// ChangeSmoother::block_rounds). The widest spans half a second of a 30 fps clip: on the crossed
// legs the change wobbled over more keys than 8, and blocks up to 8 wide left it 11 reversals where
// the clip has 4; with 16, 4 (13 wide: 5), for a change 7% larger (0.71 -> 0.75 rad at most) and
// no corner sharper. The bench slerps' repairs read the same, slerp 3's a hair smoother.
constexpr size_t kBlockWidths[] = {2, 3, 5, 8, 16};
constexpr int kBlockRounds = 20;
// A separation target no pair falls below: separation then only brings pins back.
constexpr double kNoClearanceAsked = -1e9;
// A move smaller than this (radians, the most any joint would turn) is not worth a check.
constexpr double kSmallestMove = 1e-4;

double pin_drift(const rig::Skeleton& skeleton, const VecX& q, const std::vector<rig::Pin>& pins) {
  rig::JointFrames frames;
  return worst_pin_drift(skeleton, q, pins, frames);
}

// The state of one smooth_change: the keys first..last that may move, their coordinates, how
// clear each must stay and how far its held joints may drift, and the clip at every key.
class ChangeSmoother {
 public:
  ChangeSmoother(const rig::Skeleton& skeleton, const MotionChecker& checker, const rig::KeyedMotion& clip, double ta,
                 double tb, double margin, const std::vector<std::vector<rig::Pin>>& holds, size_t first, size_t last,
                 rig::KeyedMotion& motion);

  // Each key toward its neighbours' change at its instant, until no key moves.
  void key_passes();
  // Blocks of kBlockWidths keys toward the straight change between the keys on either side.
  void block_rounds();

 private:
  // Joint j's change at key k as a rotation: the clip's, then this.
  Quat change(size_t k, size_t j) const { return clip_at_[k][j].conjugate() * motion_.rotation[k][j]; }
  // The clip at key k followed by the change slerped from key lo's to key hi's at k's instant
  // (in rotations, not Euler coordinates: near gimbal lock an average of coordinates can turn a
  // joint the long way round). Returns how far that is from key k now (the most any joint turns).
  double straight_target(size_t k, size_t lo, size_t hi, std::vector<Quat>& target) const;
  // As straight_target, with the change eased from key lo's to key hi's: the cubic that leaves lo
  // and reaches hi at the change's speed on the interval outside each (Hermite), so that the block
  // joins the motion either side without a corner. Needs the keys lo - 1 and hi + 1.
  double eased_target(size_t k, size_t lo, size_t hi, std::vector<Quat>& target) const;
  bool can_ease(size_t lo, size_t hi) const {
    return lo >= 1 && hi + 1 < clip_at_.size() && !clip_at_[lo - 1].empty() && !clip_at_[hi + 1].empty();
  }
  // Whether pushing out left the span rougher than any corner of the clip.
  bool started_rough() const { return !start_back_and_forth_.empty(); }
  // Key k moved `fraction` of the way to `target`, within the limits, its held joints brought back
  // (a step holds them only to first order); false when they still drift further than allowed.
  bool trial_pose(size_t k, const std::vector<Quat>& target, double fraction, VecX& trial) const;
  // Moves keys i .. i + width - 1 together toward the change slerped (or eased) between the keys
  // either side, by the largest of kSmoothFractions that keeps the motion no rougher there (jitter
  // counted or not), the keys and their intervals clear and the held joints held; false when none does.
  bool move_block(size_t i, size_t width, bool count_jitter);

  const rig::Skeleton& skeleton_;
  const MotionChecker& checker_;
  const std::vector<std::vector<rig::Pin>>& holds_;
  rig::KeyedMotion& motion_;
  const size_t first_, last_;
  std::vector<VecX> pose_;
  std::vector<double> required_, allowed_drift_;
  std::vector<std::vector<Quat>> clip_at_;
  SmoothnessGrid grid_;
  ClipSmoothness clip_smoothness_;
  // Per key, for the key passes over a span that pushing out left rough (move_block): the
  // back-and-forth the motion started with near it. Empty for a span that started smooth.
  std::vector<double> start_back_and_forth_;
};

ChangeSmoother::ChangeSmoother(const rig::Skeleton& skeleton, const MotionChecker& checker, const rig::KeyedMotion& clip,
                               double ta, double tb, double margin, const std::vector<std::vector<rig::Pin>>& holds,
                               size_t first, size_t last, rig::KeyedMotion& motion)
    : skeleton_(skeleton), checker_(checker), holds_(holds), motion_(motion), first_(first), last_(last) {
  const std::vector<double>& times = motion.times;
  const size_t keys = times.size();
  // Coordinates of the keys from first - 1 to last + 1, each nearest the one before.
  pose_.resize(keys);
  pose_[first - 1] = pose_from_rotations(skeleton, motion.rotation[first - 1]);
  for (size_t i = first; i <= last + 1; ++i) pose_[i] = pose_near(skeleton, motion.rotation[i], pose_[i - 1]);
  // A key clear by the margin stays so; one that was clear only of contact stays clear of that.
  required_.assign(keys, margin);
  allowed_drift_.assign(keys, kPinHold);
  for (size_t i = first; i <= last; ++i) {
    if (!clear_around(checker, times, motion.rotation, i, motion.interpolation, margin)) required_[i] = 0.0;
    allowed_drift_[i] = std::max(kPinHold, pin_drift(skeleton, pose_[i], holds[i]));
  }
  clip_at_.resize(keys);
  // The clip one key further out as well where there is one: eased_target reads the change's
  // speed on the intervals outside a block.
  for (size_t i = first >= 2 ? first - 2 : 0; i <= std::min(last + 2, keys - 1); ++i)
    clip_at_[i] = sample_clip(clip, times[i]);
  grid_ = smoothness_grid(ta, tb);
  clip_smoothness_ = measure_smoothness(clip, ta, tb);
  if (measure_smoothness(motion, ta, tb).back_and_forth > clip_smoothness_.sharpest_corner) {
    start_back_and_forth_.assign(keys, 0.0);
    for (size_t i = first; i <= last; ++i)
      start_back_and_forth_[i] = measure_smoothness_near(motion, grid_, times[i - 1], times[i + 1]).back_and_forth;
  }
}

double ChangeSmoother::straight_target(size_t k, size_t lo, size_t hi, std::vector<Quat>& target) const {
  const std::vector<double>& times = motion_.times;
  const double u = (times[k] - times[lo]) / (times[hi] - times[lo]);
  target.resize(clip_at_[k].size());
  double distance = 0.0;
  for (size_t j = 0; j < target.size(); ++j) {
    target[j] = (clip_at_[k][j] * change(lo, j).slerp(u, change(hi, j))).normalized();
    distance = std::max(distance, rig::rotation_angle_between(target[j], motion_.rotation[k][j]));
  }
  return distance;
}

double ChangeSmoother::eased_target(size_t k, size_t lo, size_t hi, std::vector<Quat>& target) const {
  const std::vector<double>& times = motion_.times;
  const double length = times[hi] - times[lo];
  const double u = (times[k] - times[lo]) / length;
  // Hermite basis at u for the end value at hi and the speeds at lo and hi (the change at lo is
  // the origin of the rotation vectors, so its own term is 0).
  const double to_hi = u * u * (3.0 - 2.0 * u), speed_lo = u * (1.0 - u) * (1.0 - u), speed_hi = u * u * (u - 1.0);
  target.resize(clip_at_[k].size());
  double distance = 0.0;
  for (size_t j = 0; j < target.size(); ++j) {
    const Quat origin = change(lo, j);
    auto from_origin = [&](size_t key) { return rig::rotation_vector(origin.conjugate() * change(key, j)); };
    const Vec3 at_hi = from_origin(hi);
    const Vec3 rate_lo = -from_origin(lo - 1) / (times[lo] - times[lo - 1]);
    const Vec3 rate_hi = (from_origin(hi + 1) - at_hi) / (times[hi + 1] - times[hi]);
    const Vec3 eased = to_hi * at_hi + length * (speed_lo * rate_lo + speed_hi * rate_hi);
    target[j] = (clip_at_[k][j] * (origin * rig::rotation_of_vector(eased))).normalized();
    distance = std::max(distance, rig::rotation_angle_between(target[j], motion_.rotation[k][j]));
  }
  return distance;
}

bool ChangeSmoother::trial_pose(size_t k, const std::vector<Quat>& target, double fraction, VecX& trial) const {
  std::vector<Quat> toward(target.size());
  for (size_t j = 0; j < target.size(); ++j) toward[j] = motion_.rotation[k][j].slerp(fraction, target[j]).normalized();
  trial = rig::clamp_to_limits(skeleton_, pose_near(skeleton_, toward, pose_[k]));
  if (pin_drift(skeleton_, trial, holds_[k]) > kPinHold) {
    SeparationOptions back;
    back.target = kNoClearanceAsked;
    back.pins = holds_[k];
    trial = separate(skeleton_, checker_.energy().body(), trial, back).pose;
  }
  return pin_drift(skeleton_, trial, holds_[k]) <= allowed_drift_[k];
}

bool ChangeSmoother::move_block(size_t i, size_t width, bool count_jitter) {
  const std::vector<double>& times = motion_.times;
  const size_t lo = i - 1, hi = i + width;  // the keys either side, which stay
  std::vector<std::vector<Quat>> target(width), saved(width);
  double distance = 0.0, required = required_[i];
  // Blocks over a span that pushing out left rough are eased into the motion either side: there
  // the change starts and stops at contact, and the straight change between the keys either side
  // keeps a stop at the block's end (on the crossed legs, a foot turning at 1.3 rad/s came to
  // rest within a key: back-and-forth 0.55 rad/s against the clip's 0.13; eased, 0.14). A smooth
  // route's blocks move straight: eased, five of the six bench slerps' spans came out with more
  // back-and-forth (0.04-0.14 -> 0.07-0.18 rad/s).
  const bool ease = count_jitter && started_rough() && can_ease(lo, hi);
  for (size_t b = 0; b < width; ++b) {
    distance = std::max(distance, ease ? eased_target(i + b, lo, hi, target[b])
                                       : straight_target(i + b, lo, hi, target[b]));
    required = std::min(required, required_[i + b]);
  }
  if (distance < kSmallestMove) return false;
  NearSmoothness near(grid_, times[lo], times[hi]);
  const ClipSmoothness before = near.measure(motion_);
  // Counted, jitter may not grow where the keys move: the clip's own jitter is over the whole span,
  // and a window held only to that gathered reversals (the bench slerps' spans allow 16).
  ClipSmoothness bound = clip_smoothness_;
  if (count_jitter) bound.jitter = 0;
  // A span that pushing out left rough (hitches larger than any corner of the clip: 43 rad/s on
  // the crossed legs, whose sharpest is 1.6) is evened key by key through moves that check a limb
  // for a moment before the next move evens it; held to the clip's back-and-forth there, the
  // crossed legs kept a 2.0 rad/s corner. Those key passes may go as far as the motion they started
  // from was rough where they move (as far as the whole span was: jitter 10 against 6 on the
  // crossed legs). A smooth route (0.3-0.9 on the bench slerps against corners of 2.3-3.1) is not
  // made rougher at all: let go so, the key passes left hitches of 0.4-1.0 rad/s that no block took out.
  if (!count_jitter && started_rough())
    for (size_t b = 0; b < width; ++b) bound.back_and_forth = std::max(bound.back_and_forth, start_back_and_forth_[i + b]);
  std::vector<VecX> trial(width);
  for (const double fraction : kSmoothFractions) {
    bool held = true;
    for (size_t b = 0; b < width && held; ++b) held = trial_pose(i + b, target[b], fraction, trial[b]);
    if (!held) continue;
    for (size_t b = 0; b < width; ++b) {
      saved[b] = motion_.rotation[i + b];
      motion_.rotation[i + b] = rotations_of(skeleton_, trial[b]);
    }
    if (no_rougher(before, near.remeasure(motion_), bound, count_jitter) &&
        clear_between(checker_, times, motion_.rotation, i, hi - 1, motion_.interpolation, required)) {
      for (size_t b = 0; b < width; ++b) pose_[i + b] = trial[b];
      return true;
    }
    for (size_t b = 0; b < width; ++b) motion_.rotation[i + b] = saved[b];
  }
  return false;
}

// No move may turn sharper where it moves the clip (no_rougher): a move toward the neighbours'
// change that contact stops part way can leave a cliff (on the bench slerps' routes, corners of
// 13-47 rad/s without this, where the slerps' are 2.3-3.1). Jitter is not counted: a wobble is
// taken out through moves that each add a reversal before the next removes two (on the
// crossed-legs fixture, counting it left corners of 4.7 rad/s where the clip's are 1.6).
void ChangeSmoother::key_passes() {
  const size_t keys = motion_.times.size();
  // A key that could not move is tried again only once a neighbour (or itself) has moved.
  std::vector<bool> moved_last(keys, true), moved_now(keys, false);
  for (int pass = 0; pass < kSmoothPasses; ++pass) {
    bool moved = false;
    std::fill(moved_now.begin(), moved_now.end(), false);
    for (size_t i = first_; i <= last_; ++i) {
      if (!moved_last[i - 1] && !moved_last[i] && !moved_last[i + 1] && !moved_now[i - 1]) continue;
      if (move_block(i, 1, false)) moved = moved_now[i] = true;
    }
    if (!moved) break;
    moved_last.swap(moved_now);
  }
}

// Key by key, a kink the neighbours share stays: where repair inserted keys milliseconds apart
// (the crossed legs sweep through each other fast), every move of the key beside the kink toward
// its neighbours' change makes the kink sharper (2.02 -> 2.03-2.12 rad/s), so the passes stop at
// 2.0 against the clip's 1.6. A block moved together toward the straight change between the keys
// on either side takes such a kink out in one move. Jitter is counted here, since a block removes
// a wobble whole: on the crossed legs the blocks left 26 reversals uncounted (25 key by key
// alone), 15 held to the whole span's count, 8 held to their window's own (move_block), then 11,
// and 4 once blocks could be 16 keys wide (kBlockWidths).
void ChangeSmoother::block_rounds() {
  const size_t keys = motion_.times.size();
  // A block is tried again only once one of its keys or the keys either side has moved.
  std::vector<bool> moved_last(keys, true), moved_now(keys, false);
  auto touched = [&](size_t lo, size_t hi) {
    for (size_t k = lo; k <= hi; ++k)
      if (moved_last[k] || moved_now[k]) return true;
    return false;
  };
  for (int round = 0; round < kBlockRounds; ++round) {
    bool moved = false;
    std::fill(moved_now.begin(), moved_now.end(), false);
    for (const size_t width : kBlockWidths) {
      for (size_t i = first_; i + width - 1 <= last_; ++i) {
        if (!touched(i - 1, i + width) || !move_block(i, width, true)) continue;
        for (size_t b = 0; b < width; ++b) moved_now[i + b] = true;
        moved = true;
      }
    }
    if (!moved) break;
    moved_last.swap(moved_now);
  }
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
  ChangeSmoother smoother(skeleton, checker, clip, ta, tb, margin, holds, first, last, motion);
  smoother.key_passes();
  smoother.block_rounds();
}

}  // namespace untangle::solver::repair_detail

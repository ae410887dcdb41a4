// Pulling repaired keys toward the clip smoothly (repair_keys.h, pull_toward_clip).
#include <algorithm>
#include <cmath>

#include "rig/euler.h"
#include "solver/clip_smoothness.h"
#include "solver/energy.h"
#include "solver/repair_keys.h"

namespace untangle::solver::repair_detail {

namespace {

// The pull toward the clip is a fraction of the way that varies smoothly over the span: a uniform
// cubic B-spline per level, its knots this many to the span at the coarsest level, doubling at each
// finer one. Finer knots would reach tighter places but turn faster: at a knot spacing s a full pull
// accelerates a joint by about |clip - route| / s^2.
constexpr int kPullKnotLevels[] = {4, 8, 16};
// Each joint is first pulled over the whole span by the first of these fractions that stays clear.
constexpr double kJointPullFractions[] = {1.0, 0.5, 0.25};
// Passes over a level's knots, each trying to raise a knot by these fractions of what it lacks of 1.
constexpr int kPullPasses = 24;
constexpr double kPullFractions[] = {1.0, 0.5, 0.25, 0.125};
// A knot closer than this to a full pull, or a move that turns no joint further than kSmallestMove
// (radians), is not worth a check.
constexpr double kFullPull = 1e-3;
constexpr double kSmallestMove = 1e-6;
// Per joint, the turn from `from` to `to` (from^-1 to), signed like `previous` (the same joint's at
// the key before) so that the turns vary continuously from key to key, or the short way round
// when there is no previous key.
std::vector<Quat> continuing_turns(const std::vector<Quat>& from, const std::vector<Quat>& to,
                                   const std::vector<Quat>& previous) {
  std::vector<Quat> turns(from.size());
  for (size_t j = 0; j < from.size(); ++j) {
    Quat r = (from[j].conjugate() * to[j]).normalized();
    const double sign = previous.empty() ? r.w() : r.coeffs().dot(previous[j].coeffs());
    if (sign < 0.0) r.coeffs() = -r.coeffs();
    turns[j] = r;
  }
  return turns;
}

// The fraction u of the turn r, the way its sign says: its angle 2 atan2(|v|, w) runs to a full
// turn, so a turn written the long way round is taken the long way.
Quat turn_power(const Quat& r, double u) {
  const double s = r.vec().norm();
  if (s < 1e-12) return Quat::Identity();
  const double angle = 2.0 * std::atan2(s, r.w());
  return Quat(Eigen::AngleAxisd(u * angle, r.vec() / s));
}

// How smoothly joint j alone plays in `motion` over [ta, tb].
ClipSmoothness joint_smoothness(const rig::KeyedMotion& motion, int j, double ta, double tb) {
  rig::KeyedMotion one;
  one.interpolation = motion.interpolation;
  one.times = motion.times;
  for (const std::vector<Quat>& key : motion.rotation) one.rotation.push_back({key[j]});
  return measure_smoothness(one, ta, tb);
}

// The uniform cubic B-spline's basis at x knot spacings from its knot.
double cubic_bspline(double x) {
  x = std::abs(x);
  if (x < 1.0) return (4.0 - 6.0 * x * x + 3.0 * x * x * x) / 6.0;
  if (x < 2.0) return (2.0 - x) * (2.0 - x) * (2.0 - x) / 6.0;
  return 0.0;
}

// Pulls the inner keys toward the clip at their instants as far as they and their intervals stay
// clear by the margin, the joints' limits and the holds keep, and no move makes the keys rougher
// where it moves them (no_rougher). Pulled key by key, each as far as it alone stays clear, a
// route got cliffs where one key could follow the clip and its neighbour could not: corners of
// 6-59 rad/s on the bench slerps, whose own sharpest is 2.3-3.1. Here the pull is smooth in time:
// 1. joint by joint over the whole route, the same fraction at every key (so the joint follows the
//    clip's own curve): the route moves every joint, and those that do not bear on the contact
//    (the legs, for a hand through the chest) go back to the clip outright;
// 2. then all joints by a fraction that varies over time as a B-spline, whose knots are raised one
//    at a time as far as the keys they reach allow; coarse knots first, then finer ones from there.
// Each joint turns from the route toward the clip by a power of the turn between them, in
// rotations: a blend of Euler coordinates jumps where the clip's rotation passes between its two
// Euler triples (turns of 3 rad in one key on the bench slerps). A blend that leaves the joint's
// limits is refused, not clamped: which triple to clamp can flip from one key to the next too.
class ClipPull {
 public:
  ClipPull(const rig::Skeleton& skeleton, const MotionChecker& checker, const rig::KeyedMotion& clip, double margin,
           const KeyHold& held, std::vector<VecX>& path, rig::KeyedMotion& route)
      : skeleton_(skeleton), checker_(checker), clip_(clip), margin_(margin), held_(held), path_(path), route_(route),
        n_(path.size()), grid_(smoothness_grid(route.times.front(), route.times.back())),
        clip_corner_(measure_smoothness(clip, route.times.front(), route.times.back()).sharpest_corner),
        from_(n_), turn_(n_) {}

  void run() {
    if (n_ < 3) return;
    measure_turns();
    for (int j = 0; j < skeleton_.joint_count(); ++j) pull_joint(j);
    for (const int knots : kPullKnotLevels) {
      measure_turns();
      pull_by_knots(knots);
    }
  }

 private:
  // From each inner key's rotations now, the turn to the clip's there, its sign kept from one key
  // to the next: where the turn passes half a turn, the short way round flips to the other side.
  void measure_turns() {
    const std::vector<Quat> none;
    for (size_t i = 1; i + 1 < n_; ++i) {
      from_[i] = route_.rotation[i];
      turn_[i] = continuing_turns(from_[i], sample_clip(clip_, route_.times[i]), i > 1 ? turn_[i - 1] : none);
    }
  }

  bool allowed(size_t i, const VecX& q) const { return within_limits(skeleton_, q) && held_(i, q); }

  void pull_joint(int j) {
    const double ta = route_.times.front(), tb = route_.times.back();
    const ClipSmoothness before = joint_smoothness(route_, j, ta, tb);
    // The joint's corners are held to the clip's sharpest of any joint. Its jitter is not held
    // here: held to its own it often could not follow the clip at all (bench pair 1 changed the
    // clip by 0.40 rad, against 0.25, and reversed more: 13 against 8); the B-spline pull after
    // this holds every joint's jitter, and verify's figures are what the report gives.
    ClipSmoothness bound;
    bound.sharpest_corner = clip_corner_;
    const std::vector<VecX> saved_path = path_;
    for (const double fraction : kJointPullFractions) {
      bool holds = true;
      for (size_t i = 1; i + 1 < n_ && holds; ++i) {
        route_.rotation[i][j] = (from_[i][j] * turn_power(turn_[i][j], fraction)).normalized();
        path_[i] = pose_near(skeleton_, route_.rotation[i], path_[i]);
        holds = allowed(i, path_[i]);
      }
      if (holds && no_rougher(before, joint_smoothness(route_, j, ta, tb), bound, false) &&
          clear_between(checker_, route_.times, route_.rotation, 1, n_ - 2, route_.interpolation, margin_))
        return;
      path_ = saved_path;
      for (size_t i = 1; i + 1 < n_; ++i) route_.rotation[i][j] = from_[i][j];
    }
  }

  void pull_by_knots(int knots) {
    const double ta = route_.times.front();
    const double spacing = (route_.times.back() - ta) / knots;
    // Knot k sits at ta + (k - 1) spacing: one beyond either end, so the pull need not vanish there.
    std::vector<double> value(knots + 3, 0.0);
    auto pull_at = [&](size_t i) {
      const double x = (route_.times[i] - ta) / spacing + 1.0;
      double sum = 0.0;
      for (int k = std::max(0, int(std::floor(x)) - 1); k <= std::min(knots + 2, int(std::floor(x)) + 2); ++k)
        sum += value[k] * cubic_bspline(x - k);
      return sum;
    };
    // Per knot, the inner keys it reaches (lo > hi: none) and the clip's smoothness near them.
    std::vector<size_t> lo(knots + 3, n_), hi(knots + 3, 0);
    std::vector<ClipSmoothness> bound(knots + 3);
    for (int k = 0; k <= knots + 2; ++k) {
      const double t_knot = ta + (k - 1) * spacing;
      for (size_t i = 1; i + 1 < n_; ++i)
        if (std::abs(route_.times[i] - t_knot) < 2.0 * spacing) lo[k] = std::min(lo[k], i), hi[k] = std::max(hi[k], i);
      if (lo[k] > hi[k]) continue;
      bound[k] = measure_smoothness_near(clip_, grid_, route_.times[lo[k] - 1], route_.times[hi[k] + 1]);
      bound[k].sharpest_corner = clip_corner_;
    }
    for (int pass = 0; pass < kPullPasses; ++pass) {
      bool moved = false;
      for (int k = 0; k <= knots + 2; ++k) {
        if (value[k] >= 1.0 - kFullPull || lo[k] > hi[k]) continue;
        const double kept = value[k];
        NearSmoothness near(grid_, route_.times[lo[k] - 1], route_.times[hi[k] + 1]);
        const ClipSmoothness before = near.measure(route_);
        for (const double fraction : kPullFractions) {
          value[k] = kept + fraction * (1.0 - kept);
          const Move move = try_keys(lo[k], hi[k], pull_at, before, bound[k], near);
          if (move == Move::kTaken) {
            moved = true;
            break;
          }
          value[k] = kept;
          if (move == Move::kNotWorthIt) break;
        }
      }
      if (!moved) break;
    }
  }

  enum class Move { kTaken, kRefused, kNotWorthIt };

  // Moves keys lo..hi each by the fraction pull(i) of its turn, and keeps the move if allowed:
  // `before` is the route's smoothness near them now (as `near` measured it), `bound` the clip's
  // (no_rougher).
  template <typename Pull>
  Move try_keys(size_t lo, size_t hi, const Pull& pull, const ClipSmoothness& before, const ClipSmoothness& bound,
                NearSmoothness& near) {
    const std::vector<double>& times = route_.times;
    const std::vector<VecX> saved_path(path_.begin() + lo, path_.begin() + hi + 1);
    const std::vector<std::vector<Quat>> saved_rotations(route_.rotation.begin() + lo, route_.rotation.begin() + hi + 1);
    bool worth = false, holds = true;
    for (size_t i = lo; i <= hi && holds; ++i) {
      const double u = pull(i);
      std::vector<Quat> blend(from_[i].size());
      for (size_t j = 0; j < blend.size(); ++j) blend[j] = (from_[i][j] * turn_power(turn_[i][j], u)).normalized();
      const VecX trial = pose_near(skeleton_, blend, path_[i]);
      worth = worth || (trial - path_[i]).cwiseAbs().maxCoeff() >= kSmallestMove;
      holds = allowed(i, trial);
      path_[i] = trial;
      route_.rotation[i] = rotations_of(skeleton_, trial);
    }
    if (worth && holds &&
        no_rougher(before, near.remeasure(route_), bound, true) &&
        clear_between(checker_, times, route_.rotation, lo, hi, route_.interpolation, margin_))
      return Move::kTaken;
    std::copy(saved_path.begin(), saved_path.end(), path_.begin() + lo);
    std::copy(saved_rotations.begin(), saved_rotations.end(), route_.rotation.begin() + lo);
    return worth ? Move::kRefused : Move::kNotWorthIt;
  }

  const rig::Skeleton& skeleton_;
  const MotionChecker& checker_;
  const rig::KeyedMotion& clip_;
  const double margin_;
  const KeyHold& held_;
  std::vector<VecX>& path_;
  rig::KeyedMotion& route_;
  const size_t n_;
  const SmoothnessGrid grid_;
  const double clip_corner_;                      // the clip's sharpest corner over the route's span
  std::vector<std::vector<Quat>> from_, turn_;    // per inner key: its rotations, and the turns to the clip
};

}  // namespace

void pull_toward_clip(const rig::Skeleton& skeleton, const MotionChecker& checker, const rig::KeyedMotion& clip,
                      double margin, const KeyHold& held, std::vector<VecX>& poses, rig::KeyedMotion& keys) {
  ClipPull(skeleton, checker, clip, margin, held, poses, keys).run();
}

}  // namespace untangle::solver::repair_detail

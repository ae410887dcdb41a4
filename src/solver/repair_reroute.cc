// Rerouting a span that pushing out cannot clear (repair_keys.h): a clear route, timed like the
// span, pulled toward the clip smoothly.
#include <algorithm>
#include <cmath>
#include <functional>

#include "rig/euler.h"
#include "rig/forward_kinematics.h"
#include "solver/clip_smoothness.h"
#include "solver/energy.h"
#include "solver/interpolate.h"
#include "solver/repair_keys.h"
#include "solver/output_motion.h"
#include "solver/pin_hold.h"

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
// Key spacings are rounded: an interval this fraction longer than kDenseSpacing is not split for it.
constexpr double kSpacingRounding = 1e-6;
// Radians: a rotation stored as floats reads back within this of its joint's limits.
constexpr double kLimitRounding = 1e-6;
// Capsule growth tried for the route, in margins (each capsule grows by this, a pair by twice it).
constexpr double kGrowths[] = {0.5, 0.25, 0.0};
// Interpolation step lengths tried for a route (radians; the first is the solver's default).
constexpr double kRouteSteps[] = {0.05, 0.035, 0.07};

bool within_limits(const rig::Skeleton& skeleton, const VecX& q) {
  return (rig::clamp_to_limits(skeleton, q) - q).cwiseAbs().maxCoeff() <= kLimitRounding;
}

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

// Pulls a route's inner keys toward the clip at their instants as far as they and their intervals
// stay clear, the joints' limits and the pins hold, and no move makes the route rougher where it
// moves it (no_rougher). Pulled key by key, each as far as it alone stays clear, the route got
// cliffs where one key could follow the clip and its neighbour could not: corners of 6-59 rad/s
// on the bench slerps, whose own sharpest is 2.3-3.1. Here the pull is smooth in time:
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
  using Held = std::function<bool(const VecX&)>;

  ClipPull(const rig::Skeleton& skeleton, const MotionChecker& checker, const rig::KeyedMotion& clip, Held held,
           std::vector<VecX>& path, rig::KeyedMotion& route)
      : skeleton_(skeleton), checker_(checker), clip_(clip), held_(std::move(held)), path_(path), route_(route),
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

  bool allowed(const VecX& q) const { return within_limits(skeleton_, q) && held_(q); }

  void pull_joint(int j) {
    const double ta = route_.times.front(), tb = route_.times.back();
    const ClipSmoothness before = joint_smoothness(route_, j, ta, tb);
    // The joint's corners are held to the clip's sharpest of any joint, its jitter to its own.
    ClipSmoothness bound = joint_smoothness(clip_, j, ta, tb);
    bound.sharpest_corner = clip_corner_;
    const std::vector<VecX> saved_path = path_;
    for (const double fraction : kJointPullFractions) {
      bool holds = true;
      for (size_t i = 1; i + 1 < n_ && holds; ++i) {
        route_.rotation[i][j] = (from_[i][j] * turn_power(turn_[i][j], fraction)).normalized();
        path_[i] = pose_near(skeleton_, route_.rotation[i], path_[i]);
        holds = allowed(path_[i]);
      }
      if (holds && no_rougher(before, joint_smoothness(route_, j, ta, tb), bound, true) &&
          clear_between(checker_, route_.times, route_.rotation, 1, n_ - 2, route_.interpolation, 0.0))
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
    for (int pass = 0; pass < kPullPasses; ++pass) {
      bool moved = false;
      for (int k = 0; k <= knots + 2; ++k) {
        if (value[k] >= 1.0 - kFullPull) continue;
        // The inner keys this knot reaches.
        const double t_knot = ta + (k - 1) * spacing;
        size_t lo = n_, hi = 0;
        for (size_t i = 1; i + 1 < n_; ++i)
          if (std::abs(route_.times[i] - t_knot) < 2.0 * spacing) lo = std::min(lo, i), hi = std::max(hi, i);
        if (lo > hi) continue;
        const double kept = value[k];
        for (const double fraction : kPullFractions) {
          value[k] = kept + fraction * (1.0 - kept);
          const Move move = try_keys(lo, hi, pull_at);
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

  // Moves keys lo..hi each by the fraction pull(i) of its turn, and keeps the move if allowed.
  template <typename Pull>
  Move try_keys(size_t lo, size_t hi, const Pull& pull) {
    const std::vector<double>& times = route_.times;
    const ClipSmoothness before = measure_smoothness_near(route_, grid_, times[lo - 1], times[hi + 1]);
    ClipSmoothness bound = measure_smoothness_near(clip_, grid_, times[lo - 1], times[hi + 1]);
    bound.sharpest_corner = clip_corner_;
    const std::vector<VecX> saved_path(path_.begin() + lo, path_.begin() + hi + 1);
    const std::vector<std::vector<Quat>> saved_rotations(route_.rotation.begin() + lo, route_.rotation.begin() + hi + 1);
    bool worth = false, holds = true;
    for (size_t i = lo; i <= hi && holds; ++i) {
      const double u = pull(i);
      std::vector<Quat> blend(from_[i].size());
      for (size_t j = 0; j < blend.size(); ++j) blend[j] = (from_[i][j] * turn_power(turn_[i][j], u)).normalized();
      const VecX trial = pose_near(skeleton_, blend, path_[i]);
      worth = worth || (trial - path_[i]).cwiseAbs().maxCoeff() >= kSmallestMove;
      holds = allowed(trial);
      path_[i] = trial;
      route_.rotation[i] = rotations_of(skeleton_, trial);
    }
    if (worth && holds &&
        no_rougher(before, measure_smoothness_near(route_, grid_, times[lo - 1], times[hi + 1]), bound, true) &&
        clear_between(checker_, times, route_.rotation, lo, hi, route_.interpolation, 0.0))
      return Move::kTaken;
    std::copy(saved_path.begin(), saved_path.end(), path_.begin() + lo);
    std::copy(saved_rotations.begin(), saved_rotations.end(), route_.rotation.begin() + lo);
    return worth ? Move::kRefused : Move::kNotWorthIt;
  }

  const rig::Skeleton& skeleton_;
  const MotionChecker& checker_;
  const rig::KeyedMotion& clip_;
  const Held held_;
  std::vector<VecX>& path_;
  rig::KeyedMotion& route_;
  const size_t n_;
  const SmoothnessGrid grid_;
  const double clip_corner_;                      // the clip's sharpest corner over the route's span
  std::vector<std::vector<Quat>> from_, turn_;    // per inner key: its rotations, and the turns to the clip
};

Reroute route_on_grown_capsules(const rig::Skeleton& skeleton, const rig::Body& body, const rig::KeyedMotion& clip,
                                size_t a, size_t b, double growth, const std::vector<rig::Pin>& pins,
                                rig::KeyedMotion& motion) {
  Reroute out;
  rig::Body grown = body;
  for (rig::Segment& segment : grown.segments) segment.radius += growth;
  const MotionChecker checker(skeleton, grown);
  const VecX qa = pose_from_rotations(skeleton, motion.rotation[a]), qb = pose_near(skeleton, motion.rotation[b], qa);
  // The walk between two fronts is sensitive to where it starts; a stalled walk is tried again
  // with other step lengths before the route is given up.
  InterpolateResult route;
  for (const double step : kRouteSteps) {
    InterpolateOptions options;
    options.pins = pins;
    options.step = step;
    // A route is judged by how smoothly it plays in the clip's time, not by how fast it is found:
    // walked in the solver's fine, even steps (no look-ahead, certified_step) it repairs the bench
    // slerps 1, 2 and 5 with corners of 4.7 / 22.2 / 4.8 rad/s, against 21.3 / 35.0 / 22.0 with
    // the look-ahead's longer, uneven ones (and with planted joints it is keyed as walked, below).
    options.look_ahead = 1.0;
    route = interpolate(skeleton, grown, qa, qb, options);
    if (route.success) break;
  }
  if (!route.success) return out;
  // The same motion the CLI and the editor make of a route, checked as glTF plays it. With planted
  // joints the route is left unsmoothed here: output smoothing lets pins drift as far as the raw
  // route did, which can exceed kPinHold; repair smooths the change itself afterwards, pins held
  // (repair_smooth.cc).
  OutputMotionOptions shape;
  shape.smooth = pins.empty();
  const OutputMotion shaped = make_output_motion(skeleton, grown, route.path, shape);
  if (!shaped.ok || shaped.motion.frames.size() < 2) return out;
  std::vector<VecX> path = shaped.motion.frames;
  rig::JointFrames pin_frames;
  auto pins_held = [&](const VecX& q) { return worst_pin_drift(skeleton, q, pins, pin_frames) <= kPinHold; };

  // The route's poses timed evenly by arc length over [t_a, t_b]; the ends are keys a and b.
  const double ta = motion.times[a], tb = motion.times[b];
  std::vector<double> arc(path.size(), 0.0);
  for (size_t i = 1; i < path.size(); ++i) arc[i] = arc[i - 1] + (path[i] - path[i - 1]).norm();
  std::vector<double> times;
  std::vector<std::vector<Quat>> rotations;
  for (size_t i = 0; i < path.size(); ++i) {
    times.push_back(arc.back() > 0.0 ? ta + (tb - ta) * arc[i] / arc.back() : ta + (tb - ta) * i / (path.size() - 1));
    rotations.push_back(rotations_of(skeleton, path[i]));
  }
  times.front() = ta;
  times.back() = tb;
  rotations.front() = motion.rotation[a];
  rotations.back() = motion.rotation[b];
  for (size_t i = 1; i < times.size(); ++i)
    if (!(times[i] > times[i - 1])) return out;  // a route too fine for the span's time
  // Keys at least as dense as the clip's, so that the pull has keys to move where the route is
  // short (between two equal poses it is one interval): the added keys lie on the route as glTF
  // plays it.
  for (size_t i = times.size() - 1; i-- > 0;) {
    const int pieces = static_cast<int>(std::ceil((times[i + 1] - times[i]) / kDenseSpacing - kSpacingRounding));
    for (int p = pieces - 1; p >= 1; --p) {
      const double u = double(p) / pieces;
      std::vector<Quat> between(rotations[i].size());
      for (size_t j = 0; j < between.size(); ++j) between[j] = rotations[i][j].slerp(u, rotations[i + 1][j]).normalized();
      const auto at = static_cast<std::ptrdiff_t>(i + 1);
      times.insert(times.begin() + at, times[i] + u * (times[i + 1] - times[i]));
      path.insert(path.begin() + at, pose_near(skeleton, between, path[i]));
      rotations.insert(rotations.begin() + at, between);
    }
  }
  for (size_t i = 1; i + 1 < path.size(); ++i)
    if (!clear_around(checker, times, rotations, i, motion.interpolation, 0.0)) return out;

  rig::KeyedMotion keyed;
  keyed.interpolation = motion.interpolation;
  keyed.times = std::move(times);
  keyed.rotation = std::move(rotations);
  ClipPull(skeleton, checker, clip, pins_held, path, keyed).run();
  times = std::move(keyed.times);
  rotations = std::move(keyed.rotation);

  rig::KeyedMotion result;
  result.interpolation = motion.interpolation;
  for (size_t k = 0; k < a; ++k) {
    result.times.push_back(motion.times[k]);
    result.rotation.push_back(motion.rotation[k]);
  }
  for (size_t i = 0; i < times.size(); ++i) {
    result.times.push_back(times[i]);
    result.rotation.push_back(rotations[i]);
  }
  for (size_t k = b + 1; k < motion.times.size(); ++k) {
    result.times.push_back(motion.times[k]);
    result.rotation.push_back(motion.rotation[k]);
  }
  for (size_t i = 1; i + 1 < times.size(); ++i) {
    const std::vector<Quat> reference = sample_clip(clip, times[i]);
    for (size_t j = 0; j < reference.size(); ++j)
      out.max_joint_change = std::max(out.max_joint_change, rig::rotation_angle_between(reference[j], rotations[i][j]));
    const std::vector<Vec3> before = rig::joint_positions(skeleton, pose_near(skeleton, reference, path[i]));
    const std::vector<Vec3> after = rig::joint_positions(skeleton, path[i]);
    for (size_t j = 0; j < before.size(); ++j)
      out.max_displacement = std::max(out.max_displacement, (after[j] - before[j]).norm());
  }
  motion = std::move(result);
  out.ok = true;
  out.keys = static_cast<int>(times.size()) - 2;
  return out;
}

}  // namespace

Reroute reroute_span(const rig::Skeleton& skeleton, const rig::Body& body, const rig::KeyedMotion& clip, size_t a,
                     size_t b, double margin, const std::vector<rig::Pin>& pins, rig::KeyedMotion& motion) {
  // The route is planned on capsules grown by half the margin (clear there is clear by the margin),
  // or by less where that leaves no way through.
  for (const double growth : kGrowths) {
    Reroute out = route_on_grown_capsules(skeleton, body, clip, a, b, growth * margin, pins, motion);
    if (out.ok) return out;
  }
  return Reroute{};
}

}  // namespace untangle::solver::repair_detail

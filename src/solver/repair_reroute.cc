// Rerouting a span that pushing out cannot clear (repair_keys.h): a clear route, timed like the
// span, pulled toward the clip smoothly.
#include <algorithm>
#include <cmath>
#include <functional>

#include "rig/euler.h"
#include "rig/forward_kinematics.h"
#include "solver/energy.h"
#include "solver/interpolate.h"
#include "solver/repair_keys.h"
#include "solver/output_motion.h"
#include "solver/pin_hold.h"

namespace untangle::solver::repair_detail {

namespace {

// Capsule growth tried for the route, in margins (each capsule grows by this, a pair by twice it).
constexpr double kGrowths[] = {0.5, 0.25, 0.0};
// The route's frames are relaxed until none turns by more than this (degrees), where a motion
// written by the CLI may turn by 5. Keyed into a clip and slerped, a frame turning by theta at
// speed v changes the velocity by v theta at its key, and the five-degree kinks of the slerp
// repairs' fast limbs (up to 8.5 rad/s) read as jitter of their own, their directions alternating:
// the six bench slerps' jitter went 16 -> 18, 0 -> 6, 16 -> 20, 16 -> 31, 16 -> 17 and 16 -> 15,
// back-and-forth up to 0.25 rad/s. At one degree: 16, 1, 14, 13, 14 and 13 (slerp 1's one reversal
// is 0.04 rad/s), back-and-forth 0.002-0.067 rad/s, no corner sharper, and each repair 0.87-1.40
// times as long (1.7-3.6 s against 1.4-4.1 s).
constexpr double kRouteCornerDeg = 1.0;
// Interpolation step lengths tried for a route (radians; the first is the solver's default).
constexpr double kRouteSteps[] = {0.05, 0.035, 0.07};

// A route slowed at an end to the clip's speed there keeps at least this share of its even speed:
// what it gives up at the ends it makes up in the middle (peaking at up to 2 - kMinEndShare times
// the even speed, time_at_arc).
constexpr double kMinEndShare = 0.25;
// Route keys closer than this in time are thinned (seconds): two route poses nearly alike, timed by
// arc length, would get key times closer than glTF's float times hold, and the clip could not be
// written ("key times collide in float"). A millisecond is a thirtieth of a 30 fps frame, and
// floats resolve it in clips of up to two hours.
constexpr double kMinRouteKeySpacing = 1e-3;

// Keeps only the route keys at the ascending indices `kept` (times, rotations and poses alike).
void keep_keys(const std::vector<size_t>& kept, std::vector<double>& times, std::vector<std::vector<Quat>>& rotations,
               std::vector<VecX>& path) {
  for (size_t k = 0; k < kept.size(); ++k) {
    if (kept[k] == k) continue;  // a vector moved onto itself would be left empty
    times[k] = times[kept[k]];
    rotations[k] = std::move(rotations[kept[k]]);
    path[k] = std::move(path[kept[k]]);
  }
  times.resize(kept.size());
  rotations.resize(kept.size());
  path.resize(kept.size());
}

// Drops the route's inner keys that fall within kMinRouteKeySpacing of the key kept before them
// or of the last key; the route's ends stay. What is left is checked as glTF plays it afterwards,
// like every route key.
void drop_crowded_keys(std::vector<double>& times, std::vector<std::vector<Quat>>& rotations, std::vector<VecX>& path) {
  const size_t last = times.size() - 1;
  std::vector<size_t> kept{0};
  for (size_t i = 1; i < last; ++i)
    if (times[i] - times[kept.back()] >= kMinRouteKeySpacing && times[last] - times[i] >= kMinRouteKeySpacing)
      kept.push_back(i);
  kept.push_back(last);
  keep_keys(kept, times, rotations, path);
}

// Keeps about one of the route's keys a clip frame (kDenseSpacing apart) wherever the route between
// two kept keys, as glTF plays it, stays clear on `checker`'s capsules; elsewhere every key. The
// route's poses come at the output motion's spacing in joint space, which timed into the clip falls
// every 8 ms or so: four keys a 30 fps frame, each one more for the pull and the smoothing to move
// and to check (the six bench slerps' repairs changed 100-144 keys a span, now 26-36).
void thin_to_frames(const MotionChecker& checker, rig::KeyInterpolation interpolation, std::vector<double>& times,
                    std::vector<std::vector<Quat>>& rotations, std::vector<VecX>& path) {
  const size_t n = times.size();
  std::vector<size_t> kept{0};
  for (size_t i = 0; i + 1 < n;) {
    size_t j = i + 1;
    while (j + 1 < n && times[j + 1] - times[i] <= kDenseSpacing * (1.0 + kSpacingSlack)) ++j;
    if (j > i + 1 && !clear_around(checker, {times[i], times[j]}, {rotations[i], rotations[j]}, 0, interpolation, 0.0))
      j = i + 1;
    kept.push_back(j);
    i = j;
  }
  keep_keys(kept, times, rotations, path);
}

// The fastest any joint turns from local rotations r0 to r1 in `seconds` (rad/s).
double fastest_turn(const std::vector<Quat>& r0, const std::vector<Quat>& r1, double seconds) {
  double fastest = 0.0;
  for (size_t j = 0; j < r0.size(); ++j) fastest = std::max(fastest, rig::rotation_angle_between(r0[j], r1[j]));
  return seconds > 0.0 ? fastest / seconds : 0.0;
}

// Where along [0, 1] of the route's time a pose at arc fraction `sigma` falls, when the route's
// speed is share_a, share_b (of the even speed) at its ends and rises smoothly between them:
// w(u) = share_a (1 - u) + share_b u + (2 - share_a - share_b) sin^2(pi u), whose mean is 1, so
// the route still takes the whole span. Its integral is inverted by bisection (it only grows).
double time_at_arc(double sigma, double share_a, double share_b) {
  const double bump = 2.0 - share_a - share_b;
  auto covered = [&](double u) {
    return share_a * (u - 0.5 * u * u) + 0.5 * share_b * u * u + bump * (0.5 * u - std::sin(2.0 * kPi * u) / (4.0 * kPi));
  };
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (covered(mid) < sigma ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The speeds (shares of the even speed, time_at_arc) a route timed over [ta, tb] may have at its
// ends: no faster than the clip there, read two ways. Outside the span is the clip the route joins
// (none at the clip's ends, which hold the first and last pose): a route that reaches the clip's
// last key at the slerp's speed speeds up into the stop. Inside is the clip the route replaces.
// Which plays better depends on the route: of the six bench slerps' repairs, the outside timing
// played smoother for 2 and 5 (pair 5: back-and-forth 0.017 against 0.031 rad/s, jitter 16 against
// 24, sharpest corner 2.01 against 2.64), the inside one for the other four. One pair of shares
// when both read alike.
std::vector<std::pair<double, double>> end_shares(const rig::KeyedMotion& clip, const std::vector<std::vector<Quat>>& rotations,
                                                  const std::vector<double>& arc, double ta, double tb) {
  const size_t n = rotations.size();
  if (!(arc.back() > 0.0) || n <= 2) return {{1.0, 1.0}};
  const double h = 1.0 / kSmoothnessRate, even = (tb - ta) / arc.back();  // seconds per radian of route
  const double route_a = fastest_turn(rotations[0], rotations[1], even * arc[1]);
  const double route_b = fastest_turn(rotations[n - 2], rotations[n - 1], even * (arc[n - 1] - arc[n - 2]));
  auto share = [](double route, double clip_speed) { return route > clip_speed ? std::max(kMinEndShare, clip_speed / route) : 1.0; };
  const double inside_a = fastest_turn(sample_clip(clip, ta), sample_clip(clip, std::min(tb, ta + h)), std::min(h, tb - ta));
  const double inside_b = fastest_turn(sample_clip(clip, std::max(ta, tb - h)), sample_clip(clip, tb), std::min(h, tb - ta));
  const double outside_a = fastest_turn(sample_clip(clip, ta - h), sample_clip(clip, ta), h);
  const double outside_b = fastest_turn(sample_clip(clip, tb), sample_clip(clip, tb + h), h);
  std::vector<std::pair<double, double>> shares{{share(route_a, outside_a), share(route_b, outside_b)}};
  const std::pair<double, double> inside{share(route_a, inside_a), share(route_b, inside_b)};
  if (inside != shares.front()) shares.push_back(inside);
  return shares;
}

// A route's keys: times, local rotations and coordinates (one per key).
struct TimedRoute {
  std::vector<double> times;
  std::vector<std::vector<Quat>> rotations;
  std::vector<VecX> path;
};

// The route's poses (path, their rotations, arc lengths along it) timed over [ta, tb] with its
// speed share_a, share_b of the even speed at its ends (time_at_arc), thinned to about a clip
// frame apart (thin_to_frames), and keyed at least kDenseSpacing apart.
TimedRoute time_route(const rig::Skeleton& skeleton, const MotionChecker& checker, rig::KeyInterpolation interpolation,
                      const std::vector<VecX>& poses, const std::vector<std::vector<Quat>>& poses_rotations,
                      const std::vector<double>& arc, double ta, double tb, double share_a, double share_b) {
  TimedRoute out{{}, poses_rotations, poses};
  std::vector<double>& times = out.times;
  std::vector<std::vector<Quat>>& rotations = out.rotations;
  std::vector<VecX>& path = out.path;
  for (size_t i = 0; i < path.size(); ++i)
    times.push_back(arc.back() > 0.0 ? ta + (tb - ta) * time_at_arc(arc[i] / arc.back(), share_a, share_b)
                                     : ta + (tb - ta) * i / (path.size() - 1));
  times.front() = ta;
  times.back() = tb;
  drop_crowded_keys(times, rotations, path);
  thin_to_frames(checker, interpolation, times, rotations, path);
  // Keys at least as dense as the clip's, so that the pull has keys to move where the route is
  // short (between two equal poses it is one interval): the added keys lie on the route as glTF
  // plays it.
  // Each interval is split from its far end back, between its own two keys (not the key just
  // inserted after them, which would pile the new keys up against the first).
  for (size_t i = times.size() - 1; i-- > 0;) {
    const double t0 = times[i], t1 = times[i + 1];
    const std::vector<Quat> r0 = rotations[i], r1 = rotations[i + 1];
    const int pieces = static_cast<int>(std::ceil((t1 - t0) / kDenseSpacing - kSpacingSlack));
    for (int p = pieces - 1; p >= 1; --p) {
      const double u = double(p) / pieces;
      std::vector<Quat> between(r0.size());
      for (size_t j = 0; j < between.size(); ++j) between[j] = r0[j].slerp(u, r1[j]).normalized();
      const auto at = static_cast<std::ptrdiff_t>(i + 1);
      times.insert(times.begin() + at, t0 + u * (t1 - t0));
      path.insert(path.begin() + at, pose_near(skeleton, between, path[i]));
      rotations.insert(rotations.begin() + at, between);
    }
  }
  return out;
}

// `motion` with its keys a..b replaced by the route's (whose ends are keys a and b).
rig::KeyedMotion spliced(const rig::KeyedMotion& motion, size_t a, size_t b, const std::vector<double>& times,
                         const std::vector<std::vector<Quat>>& rotations) {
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
  return result;
}

// `smooth_and_read` smooths a routed motion in place and reads how it plays over the route's time
// (measure_smoothness): a timing is judged by the motion repair ends with.
Reroute route_on_grown_capsules(const rig::Skeleton& skeleton, const rig::Body& body, const rig::KeyedMotion& clip,
                                size_t a, size_t b, double growth, const std::vector<rig::Pin>& pins,
                                const std::function<ClipSmoothness(rig::KeyedMotion&)>& smooth_and_read,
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
  shape.corner_threshold_deg = kRouteCornerDeg;
  shape.certify_smoothing = true;
  const OutputMotion shaped = make_output_motion(skeleton, grown, route.path, shape);
  if (!shaped.ok || shaped.motion.frames.size() < 2) return out;
  std::vector<VecX> path = shaped.motion.frames;
  rig::JointFrames pin_frames;
  auto pins_held = [&](const VecX& q) { return worst_pin_drift(skeleton, q, pins, pin_frames) <= kPinHold; };

  // The route's poses timed by arc length over [t_a, t_b]; the ends are keys a and b. A route
  // around is longer than the clip's way, so timed evenly it can leave key a and reach key b faster
  // than the clip moves there: a corner sharper than the clip's where the two meet (the bench
  // slerps 0 and 2 stopped at 1.21-1.23 times the slerp's speed). There it moves no faster than
  // the clip does (at least kMinEndShare of the even speed) and makes up the time in the middle.
  // Two timings are tried (end_shares), each pulled and smoothed as repair will smooth it
  // (smooth_and_read), and the one that plays smoother is kept.
  const double ta = motion.times[a], tb = motion.times[b];
  std::vector<double> arc(path.size(), 0.0);
  for (size_t i = 1; i < path.size(); ++i) arc[i] = arc[i - 1] + (path[i] - path[i - 1]).norm();
  std::vector<std::vector<Quat>> rotations;
  for (const VecX& q : path) rotations.push_back(rotations_of(skeleton, q));
  rotations.front() = motion.rotation[a];
  rotations.back() = motion.rotation[b];
  const std::vector<std::pair<double, double>> shares = end_shares(clip, rotations, arc, ta, tb);
  const double clip_corner = measure_smoothness(clip, ta, tb).sharpest_corner;
  bool found = false;
  rig::KeyedMotion result;
  ClipSmoothness best;
  for (const auto& [share_a, share_b] : shares) {
    TimedRoute timed = time_route(skeleton, checker, motion.interpolation, path, rotations, arc, ta, tb, share_a, share_b);
    bool clear = true;
    for (size_t i = 1; i + 1 < timed.path.size() && clear; ++i)
      clear = clear_around(checker, timed.times, timed.rotations, i, motion.interpolation, 0.0);
    if (!clear) continue;
    rig::KeyedMotion keyed;
    keyed.interpolation = motion.interpolation;
    keyed.times = std::move(timed.times);
    keyed.rotation = std::move(timed.rotations);
    pull_toward_clip(skeleton, checker, clip, 0.0, [&](size_t, const VecX& q) { return pins_held(q); }, timed.path, keyed);
    timed.times = std::move(keyed.times);
    timed.rotations = std::move(keyed.rotation);
    rig::KeyedMotion joined = spliced(motion, a, b, timed.times, timed.rotations);
    const ClipSmoothness plays = smooth_and_read(joined);
    // The smoother of the two: one no sharper than the clip before one that is, then the one
    // with less back-and-forth (or, both sharper, the less sharp).
    const bool as_sharp = plays.sharpest_corner <= clip_corner * (1.0 + kCornerRounding);
    const bool best_as_sharp = best.sharpest_corner <= clip_corner * (1.0 + kCornerRounding);
    const bool better = !found || (as_sharp && !best_as_sharp) ||
                        (as_sharp && best_as_sharp && plays.back_and_forth < best.back_and_forth) ||
                        (!as_sharp && !best_as_sharp && plays.sharpest_corner < best.sharpest_corner);
    if (better) {
      found = true;
      result = std::move(joined);
      best = plays;
    }
  }
  if (!found) return out;
  motion = std::move(result);
  out.ok = true;
  return out;
}

}  // namespace

Reroute reroute_span(const rig::Skeleton& skeleton, const rig::Body& body, const rig::KeyedMotion& clip, size_t a,
                     size_t b, double margin, const std::vector<rig::Pin>& pins, bool smooth, rig::KeyedMotion& motion) {
  // The route is planned on capsules grown by half the margin (clear there is clear by the margin),
  // or by less where that leaves no way through.
  const MotionChecker checker(skeleton, body);
  const double ta = motion.times[a], tb = motion.times[b];
  auto smooth_and_read = [&](rig::KeyedMotion& routed) {
    if (smooth) smooth_change(skeleton, checker, clip, ta, tb, margin, std::vector<std::vector<rig::Pin>>(routed.times.size(), pins), routed);
    return measure_smoothness(routed, ta, tb);
  };
  for (const double growth : kGrowths) {
    Reroute out = route_on_grown_capsules(skeleton, body, clip, a, b, growth * margin, pins, smooth_and_read, motion);
    if (out.ok) return out;
  }
  return Reroute{};
}

}  // namespace untangle::solver::repair_detail

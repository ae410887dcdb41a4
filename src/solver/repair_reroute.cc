// Rerouting a span that pushing out cannot clear (repair_keys.h): a clear route, timed like the
// span, pulled toward the clip smoothly.
#include <algorithm>
#include <cmath>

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
// Interpolation step lengths tried for a route (radians; the first is the solver's default).
constexpr double kRouteSteps[] = {0.05, 0.035, 0.07};

// Route keys closer than this in time are thinned (seconds): two route poses nearly alike, timed by
// arc length, would get key times closer than glTF's float times hold, and the clip could not be
// written ("key times collide in float"). A millisecond is a thirtieth of a 30 fps frame, and
// floats resolve it in clips of up to two hours.
constexpr double kMinRouteKeySpacing = 1e-3;

// Drops the route's inner keys that fall within kMinRouteKeySpacing of the key kept before them
// or of the last key; the route's ends stay. What is left is checked as glTF plays it afterwards,
// like every route key.
void drop_crowded_keys(std::vector<double>& times, std::vector<std::vector<Quat>>& rotations, std::vector<VecX>& path) {
  size_t kept = 1;
  auto keep = [&](size_t i) {
    if (i != kept) {
      times[kept] = times[i];
      rotations[kept] = std::move(rotations[i]);
      path[kept] = std::move(path[i]);
    }
    ++kept;
  };
  const size_t last = times.size() - 1;
  for (size_t i = 1; i < last; ++i)
    if (times[i] - times[kept - 1] >= kMinRouteKeySpacing && times[last] - times[i] >= kMinRouteKeySpacing) keep(i);
  keep(last);
  times.resize(kept);
  rotations.resize(kept);
  path.resize(kept);
}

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
  drop_crowded_keys(times, rotations, path);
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
  for (size_t i = 1; i + 1 < path.size(); ++i)
    if (!clear_around(checker, times, rotations, i, motion.interpolation, 0.0)) return out;

  rig::KeyedMotion keyed;
  keyed.interpolation = motion.interpolation;
  keyed.times = std::move(times);
  keyed.rotation = std::move(rotations);
  pull_toward_clip(skeleton, checker, clip, 0.0, [&](size_t, const VecX& q) { return pins_held(q); }, path, keyed);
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

#include "solver/separate.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/constraints.h"
#include "rig/segment_distance.h"

namespace untangle::solver {

namespace {

// Pins are corrected fully each iteration (the line search guards the step) and held to this, in
// metres summed over the pins, before separation stops.
constexpr double kPinTolerance = 1e-5;
// How far (metres, summed) a step may let pins drift on the way: linearised steps are not exact.
constexpr double kPinSlack = 1e-3;
// Step halvings tried before an iteration gives up on lowering the shortfall.
constexpr int kLineSearchHalvings = 10;
// Linearised steps approach the target from below without reaching it: they aim this much above.
constexpr double kAimAbove = 1e-4;  // metres
// A coordinate at a bound within this is held when the step pushes it further out.
constexpr double kAtBound = 1e-9;

// The unit direction from segment b's closest point to segment a's, or where the axes meet, their
// common normal (any normal of a when they are parallel too).
Vec3 separation_direction(const Vec3& separation, const Vec3& axis_a, const Vec3& axis_b) {
  const double norm = separation.norm();
  if (norm > 1e-12) return separation / norm;
  Vec3 normal = axis_a.cross(axis_b);
  if (normal.norm() < 1e-12) normal = axis_a.unitOrthogonal().cross(axis_a);
  if (normal.norm() < 1e-12) return Vec3::UnitX();
  return normal.normalized();
}

// A pair's closest points at the frames' pose, its clearance and the unit direction from b to a.
struct ClosestPoints {
  Vec3 on_a, on_b, direction;
  int joint_a = -1, joint_b = -1;
  double clearance = 0.0;
};

ClosestPoints closest_points(const rig::Body& body, const rig::JointFrames& frames, int pair) {
  const rig::Segment& a = body.segments[body.pairs[pair].a];
  const rig::Segment& b = body.segments[body.pairs[pair].b];
  const Vec3 pa = rig::segment_start(frames, a), pb = rig::segment_start(frames, b);
  const Vec3 da = rig::segment_end(frames, a) - pa, db = rig::segment_end(frames, b) - pb;
  double s, t;
  Vec3 separation;
  rig::closest_parameters(pa, da, da.squaredNorm(), pb, db, db.squaredNorm(), s, t, separation);
  ClosestPoints out;
  out.on_a = pa + s * da;
  out.on_b = pb + t * db;
  out.direction = separation_direction(separation, da, db);
  out.joint_a = a.joint;
  out.joint_b = b.joint;
  out.clearance = separation.norm() - a.radius - b.radius;
  return out;
}

// Adds to `row` the motion of point p (carried by `joint`'s subtree) along n: coordinate k of each
// joint from `joint` up turns p about that joint's origin.
void add_point_motion(const rig::Skeleton& skeleton, const rig::JointFrames& frames, int joint, const Vec3& p,
                      const Vec3& n, double sign, MatX& rows, Eigen::Index r) {
  for (int j = joint; j >= 0; j = skeleton.joint(j).parent) {
    const Vec3 lever = p - frames.position[j];
    for (int a = 0; a < 3; ++a) rows(r, 3 * j + a) += sign * n.dot(frames.axes[j].col(a).cross(lever));
  }
}

struct Shortfall {
  double total = 0.0;  // sum over pairs of max(0, target - D)
  double min_clearance = std::numeric_limits<double>::infinity();
  int worst = -1;
};

Shortfall shortfall_of(const std::vector<double>& clearance, double target) {
  Shortfall s;
  for (size_t p = 0; p < clearance.size(); ++p) {
    s.total += std::max(0.0, target - clearance[p]);
    if (clearance[p] < s.min_clearance) {
      s.min_clearance = clearance[p];
      s.worst = static_cast<int>(p);
    }
  }
  return s;
}

double pin_drift(const rig::JointFrames& frames, const std::vector<rig::Pin>& pins) {
  double drift = 0.0;
  for (const rig::Pin& pin : pins) drift += (frames.position[pin.joint] - pin.target).norm();
  return drift;
}

// All pair clearances at q (and the frames, for the next linearisation).
std::vector<double> all_clearances(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& q,
                                   rig::JointFrames& frames) {
  rig::forward_kinematics(skeleton, q, frames);
  std::vector<double> out(body.pairs.size());
  for (size_t p = 0; p < body.pairs.size(); ++p) {
    out[p] = closest_points(body, frames, static_cast<int>(p)).clearance;
  }
  return out;
}

// Least-norm dq over the coordinates not held with rows * dq = rhs (damped), holding every
// coordinate the solution pushes past a limit and solving again.
VecX least_norm_step(const rig::Skeleton& skeleton, const VecX& q, const MatX& rows, const VecX& rhs,
                     std::vector<bool> held, double damping) {
  const int n = skeleton.coordinate_count();
  VecX dq = VecX::Zero(n);
  for (int round = 0; round < 8; ++round) {
    MatX W = rows;
    for (int k = 0; k < n; ++k)
      if (held[k]) W.col(k).setZero();
    MatX normal = W * W.transpose();
    normal.diagonal().array() += damping;
    dq = W.transpose() * normal.ldlt().solve(rhs);
    bool changed = false;
    for (int k = 0; k < n; ++k) {
      if (held[k]) continue;
      const bool past = (dq[k] < 0.0 && q[k] <= skeleton.lower(k) + kAtBound) ||
                        (dq[k] > 0.0 && q[k] >= skeleton.upper(k) - kAtBound);
      if (past) held[k] = changed = true;
    }
    if (!changed) break;
  }
  return dq;
}

}  // namespace

void clearance_gradients(const rig::Skeleton& skeleton, const rig::Body& body, const rig::JointFrames& frames,
                         const std::vector<int>& pairs, VecX& clearance, MatX& rows) {
  clearance.resize(static_cast<Eigen::Index>(pairs.size()));
  rows.setZero(static_cast<Eigen::Index>(pairs.size()), skeleton.coordinate_count());
  for (size_t i = 0; i < pairs.size(); ++i) {
    const ClosestPoints c = closest_points(body, frames, pairs[i]);
    clearance[i] = c.clearance;
    const Eigen::Index r = static_cast<Eigen::Index>(i);
    add_point_motion(skeleton, frames, c.joint_a, c.on_a, c.direction, 1.0, rows, r);
    add_point_motion(skeleton, frames, c.joint_b, c.on_b, c.direction, -1.0, rows, r);
  }
}

SeparationResult separate(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& start,
                          const SeparationOptions& options) {
  const int n = skeleton.coordinate_count();
  std::vector<bool> held(n);
  for (int k = 0; k < n; ++k)
    held[k] = !skeleton.is_free(k) || (!options.movable.empty() && !options.movable[k]);

  SeparationResult result;
  result.pose = start;
  rig::JointFrames frames;
  std::vector<double> clearance = all_clearances(skeleton, body, result.pose, frames);
  Shortfall now = shortfall_of(clearance, options.target);
  double drift = pin_drift(frames, options.pins);

  // One linearised step: watched pairs rise to the target (or, for a pin correction, hold), the
  // pins come back; then the step is capped and halved until `accept(shortfall, drift)` holds.
  auto try_step = [&](bool ask_clearance, auto accept) {
    std::vector<int> watched;
    for (size_t p = 0; p < clearance.size(); ++p)
      if (clearance[p] < options.target + options.watch) watched.push_back(static_cast<int>(p));
    VecX d;
    MatX pair_rows;
    clearance_gradients(skeleton, body, frames, watched, d, pair_rows);
    const Eigen::Index m = pair_rows.rows(), pin_rows = 3 * static_cast<Eigen::Index>(options.pins.size());
    MatX rows(m + pin_rows, n);
    VecX rhs(m + pin_rows);
    rows.topRows(m) = pair_rows;
    for (Eigen::Index i = 0; i < m; ++i) rhs[i] = ask_clearance ? std::max(0.0, options.target + kAimAbove - d[i]) : 0.0;
    for (size_t i = 0; i < options.pins.size(); ++i) {
      const Eigen::Index r = m + 3 * static_cast<Eigen::Index>(i);
      rows.middleRows(r, 3) = position_jacobian(skeleton, frames, options.pins[i].joint);
      rhs.segment<3>(r) = -(frames.position[options.pins[i].joint] - options.pins[i].target);
    }
    VecX dq = least_norm_step(skeleton, result.pose, rows, rhs, held, options.damping);
    if (dq.norm() > options.max_step) dq *= options.max_step / dq.norm();
    dq *= limit_fraction(skeleton, result.pose, dq);
    for (int h = 0; h <= kLineSearchHalvings && dq.norm() > 1e-12; ++h, dq *= 0.5) {
      const VecX candidate = result.pose + dq;
      rig::JointFrames trial_frames;
      std::vector<double> trial = all_clearances(skeleton, body, candidate, trial_frames);
      const Shortfall after = shortfall_of(trial, options.target);
      const double trial_drift = pin_drift(trial_frames, options.pins);
      if (!accept(after, trial_drift)) continue;
      result.pose = candidate;
      clearance.swap(trial);
      frames = std::move(trial_frames);
      now = after;
      drift = trial_drift;
      return true;
    }
    return false;
  };
  // Separating steps lower the shortfall and may let pins drift by the slack (linearised steps
  // bend them a little); a pin correction then brings them back without losing clearance.
  auto separates = [&](const Shortfall& after, double trial_drift) {
    return trial_drift <= std::max(drift, kPinSlack) && after.total + trial_drift < now.total + drift;
  };
  auto corrects_pins = [&](const Shortfall& after, double trial_drift) {
    return trial_drift < drift && after.total <= now.total;
  };
  for (; (now.total > 0.0 || drift > kPinTolerance) && result.iterations < options.max_iterations;
       ++result.iterations) {
    bool moved = false;
    if (now.total > 0.0) moved = try_step(true, separates);
    if (drift > kPinTolerance) moved = try_step(false, corrects_pins) || moved;
    if (!moved) break;
  }
  result.separated = now.total <= 0.0;
  result.min_clearance = now.min_clearance;
  result.worst_pair = now.worst;
  result.pin_drift = drift;
  return result;
}

}  // namespace untangle::solver

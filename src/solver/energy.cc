#include "solver/energy.h"

#include <cmath>
#include <limits>

#include "rig/segment_distance.h"

namespace untangle::solver {

RepulsiveEnergy::RepulsiveEnergy(const rig::Skeleton& skeleton, const rig::Body& body)
    : skeleton_(skeleton), body_(body) {}

EnergySample RepulsiveEnergy::evaluate(const VecX& q, std::vector<double>* clearances) const {
  return accumulate(q, false, clearances);
}

EnergySample RepulsiveEnergy::evaluate_with_gradient(const VecX& q, VecX& gradient,
                                                     std::vector<double>* clearances) const {
  EnergySample sample = accumulate(q, true, clearances);
  const int n = skeleton_.joint_count();
  gradient.setZero(skeleton_.coordinate_count());
  if (!std::isfinite(sample.energy)) return sample;
  // Sum forces and torques of every subtree into its root (children come after parents).
  for (int j = n - 1; j > 0; --j) {
    const int p = skeleton_.joint(j).parent;
    force_[p] += force_[j];
    torque_[p] += torque_[j];
  }
  for (int j = 1; j < n; ++j) {
    const Vec3 moment = torque_[j] - frames_.position[j].cross(force_[j]);
    for (int a = 0; a < 3; ++a)
      if (skeleton_.is_free(3 * j + a)) gradient[3 * j + a] = frames_.axes[j].col(a).dot(moment);
  }
  return sample;
}


void RepulsiveEnergy::place_segments(const VecX& q) const {
  rig::forward_kinematics(skeleton_, q, frames_);
  // Segment axes once per evaluation, not once per pair.
  const size_t segments = body_.segments.size();
  start_.resize(segments);
  axis_.resize(segments);
  length2_.resize(segments);
  for (size_t i = 0; i < segments; ++i) {
    start_[i] = rig::segment_start(frames_, body_.segments[i]);
    axis_[i] = rig::segment_end(frames_, body_.segments[i]) - start_[i];
    length2_[i] = axis_[i].squaredNorm();
  }
}

// Clearance of one pair at the placed segments; separation and s locate its closest points.
double RepulsiveEnergy::pair_clearance(int pair, Vec3& separation, double& s) const {
  const int ia = body_.pairs[pair].a, ib = body_.pairs[pair].b;
  double t;
  rig::closest_parameters(start_[ia], axis_[ia], length2_[ia], start_[ib], axis_[ib], length2_[ib], s, t, separation);
  return separation.norm() - body_.segments[ia].radius - body_.segments[ib].radius;
}

EnergySample RepulsiveEnergy::clearances_of(const VecX& q, const std::vector<int>& pairs,
                                            std::vector<double>& clearances) const {
  place_segments(q);
  clearances.resize(body_.pairs.size());
  EnergySample sample;
  sample.min_clearance = std::numeric_limits<double>::infinity();
  Vec3 separation;
  double s;
  for (int p : pairs) {
    const double d = pair_clearance(p, separation, s);
    clearances[p] = d;
    if (d < sample.min_clearance) {
      sample.min_clearance = d;
      sample.closest_pair = p;
    }
  }
  return sample;
}

EnergySample RepulsiveEnergy::accumulate(const VecX& q, bool with_gradient,
                                         std::vector<double>* clearances) const {
  place_segments(q);
  const int n = skeleton_.joint_count();
  if (with_gradient) {
    force_.assign(n, Vec3::Zero());
    torque_.assign(n, Vec3::Zero());
  }
  if (clearances) clearances->resize(body_.pairs.size());
  EnergySample sample;
  sample.min_clearance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < body_.pairs.size(); ++i) {
    Vec3 separation;
    double s;
    const double d = pair_clearance(static_cast<int>(i), separation, s);
    const double distance = separation.norm();
    const int ia = body_.pairs[i].a;
    const rig::Segment& sa = body_.segments[ia];
    const rig::Segment& sb = body_.segments[body_.pairs[i].b];
    if (clearances) (*clearances)[i] = d;
    if (d < sample.min_clearance) {
      sample.min_clearance = d;
      sample.closest_pair = static_cast<int>(i);
    }
    if (d <= 0.0) {
      sample.energy = std::numeric_limits<double>::infinity();
      continue;
    }
    sample.energy += 1.0 / d;
    if (with_gradient && distance > 0.0) {
      // dE/dD = -1/D^2 along the unit separation on the first closest point, opposite on the
      // second. The second point is on1 - separation and separation x g = 0, so both torques
      // about the origin are on1 x g.
      const Vec3 g = (-1.0 / (d * d * distance)) * separation;
      const Vec3 on1 = start_[ia] + s * axis_[ia];
      const Vec3 moment = on1.cross(g);
      force_[sa.joint] += g;
      torque_[sa.joint] += moment;
      force_[sb.joint] -= g;
      torque_[sb.joint] -= moment;
    }
  }
  return sample;
}

}  // namespace untangle::solver

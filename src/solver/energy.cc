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

EnergySample RepulsiveEnergy::accumulate(const VecX& q, bool with_gradient,
                                         std::vector<double>* clearances) const {
  rig::forward_kinematics(skeleton_, q, frames_);
  const int n = skeleton_.joint_count();
  if (with_gradient) {
    force_.assign(n, Vec3::Zero());
    torque_.assign(n, Vec3::Zero());
  }
  if (clearances) clearances->resize(body_.pairs.size());
  EnergySample sample;
  sample.min_clearance = std::numeric_limits<double>::infinity();
  const auto& pos = frames_.position;
  for (size_t i = 0; i < body_.pairs.size(); ++i) {
    const rig::Segment& s = body_.segments[body_.pairs[i].a];
    const rig::Segment& t = body_.segments[body_.pairs[i].b];
    const rig::ClosestPoints cp = rig::closest_points(pos[s.joint], pos[s.child], pos[t.joint], pos[t.child]);
    const double d = cp.distance - s.radius - t.radius;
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
    if (with_gradient && cp.distance > 0.0) {
      // dE/dD = -1/D^2 acts along the unit separation on the first point, opposite on the second.
      const Vec3 g = (-1.0 / (d * d) / cp.distance) * (cp.on1 - cp.on2);
      force_[s.joint] += g;
      torque_[s.joint] += cp.on1.cross(g);
      force_[t.joint] -= g;
      torque_[t.joint] -= cp.on2.cross(g);
    }
  }
  return sample;
}

}  // namespace untangle::solver

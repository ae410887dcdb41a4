#include "runtime/pose_tools.h"

namespace untangle::runtime {

PoseTools::PoseTools(const rig::Skeleton& skeleton, const rig::Body& body)
    : dragger_(skeleton, body), energy_(skeleton, body) {}

DragResult PoseTools::drag(const VecX& q, int joint, const Vec3& target, const std::vector<rig::Pin>& pins,
                           const DragOptions& options) const {
  return dragger_.drag(q, joint, target, pins, options);
}

DragResult PoseTools::turn(const VecX& q, int k, double radians, const DragOptions& options) const {
  return dragger_.turn(q, k, radians, options);
}

PoseReading PoseTools::read(const VecX& q) const {
  const solver::EnergySample s = energy_.evaluate(q);
  return {s.energy, s.min_clearance, s.closest_pair};
}

std::vector<double> PoseTools::clearances(const VecX& q) const {
  std::vector<double> c;
  energy_.evaluate(q, &c);
  return c;
}

}  // namespace untangle::runtime

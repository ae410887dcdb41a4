#include "solver/path_metrics.h"

#include <algorithm>
#include <cmath>

#include "rig/forward_kinematics.h"

namespace untangle::solver {

namespace {
// Per-joint rotation vectors (stacked, #joints x 3) of the step from a to b.
VecX step_vector(const rig::Skeleton& skeleton, const VecX& a, const VecX& b) {
  VecX v(3 * skeleton.joint_count());
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const Quat qa = rig::local_rotation(skeleton.joint(j), a.segment<3>(3 * j));
    const Quat qb = rig::local_rotation(skeleton.joint(j), b.segment<3>(3 * j));
    const Eigen::AngleAxisd turn(qa.conjugate() * qb);
    const double angle = turn.angle() > kPi ? turn.angle() - 2 * kPi : turn.angle();
    v.segment<3>(3 * j) = angle * turn.axis();
  }
  return v;
}
}  // namespace

PathMetrics measure_path(const rig::Skeleton& skeleton, const std::vector<VecX>& path) {
  PathMetrics m;
  VecX previous;
  for (size_t k = 1; k < path.size(); ++k) {
    const VecX v = step_vector(skeleton, path[k - 1], path[k]);
    const double n = v.norm();
    if (n < 1e-12) continue;  // a repeated pose makes no corner
    m.length += n;
    if (previous.size() > 0) {
      const double c = std::clamp(previous.dot(v) / (previous.norm() * n), -1.0, 1.0);
      m.sharpest_corner = std::max(m.sharpest_corner, std::acos(c) * kRadToDeg);
    }
    previous = v;
  }
  return m;
}

}  // namespace untangle::solver

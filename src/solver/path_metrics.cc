#include "solver/path_metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "rig/forward_kinematics.h"

namespace untangle::solver {

namespace {
std::vector<Quat> local_rotations(const rig::Skeleton& skeleton, const VecX& q) {
  std::vector<Quat> out(skeleton.joint_count());
  for (int j = 0; j < skeleton.joint_count(); ++j) out[j] = rig::local_rotation(skeleton.joint(j), q.segment<3>(3 * j));
  return out;
}

// Per-joint rotation vectors (stacked, #joints x 3) of the step between two poses' local rotations.
VecX step_vector(const std::vector<Quat>& a, const std::vector<Quat>& b) {
  VecX v(3 * a.size());
  for (size_t j = 0; j < a.size(); ++j) {
    const Eigen::AngleAxisd turn(a[j].conjugate() * b[j]);
    const double angle = turn.angle() > kPi ? turn.angle() - 2 * kPi : turn.angle();
    v.segment<3>(3 * j) = angle * turn.axis();
  }
  return v;
}
}  // namespace

PathMetrics measure_path(const rig::Skeleton& skeleton, const std::vector<VecX>& path, double stop_above) {
  PathMetrics m;
  VecX previous;
  std::vector<Quat> before = path.empty() ? std::vector<Quat>{} : local_rotations(skeleton, path.front()), after;
  for (size_t k = 1; k < path.size(); ++k) {
    after = local_rotations(skeleton, path[k]);
    const VecX v = step_vector(before, after);
    before.swap(after);
    const double n = v.norm();
    if (n < 1e-12) continue;  // a repeated pose makes no corner
    m.length += n;
    if (previous.size() > 0) {
      const double c = std::clamp(previous.dot(v) / (previous.norm() * n), -1.0, 1.0);
      m.sharpest_corner = std::max(m.sharpest_corner, std::acos(c) * kRadToDeg);
      if (m.sharpest_corner > stop_above) break;
    }
    previous = v;
  }
  return m;
}

}  // namespace untangle::solver

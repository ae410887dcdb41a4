#include "solver/path_metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "rig/euler.h"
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
  for (size_t j = 0; j < a.size(); ++j) v.segment<3>(3 * j) = rig::rotation_vector(a[j].conjugate() * b[j]);
  return v;
}
}  // namespace

namespace {
// The figures of a path taken one step at a time.
class PathMeasure {
 public:
  // Adds the step between two consecutive poses' local rotations.
  void step(const std::vector<Quat>& before, const std::vector<Quat>& after) {
    const VecX v = step_vector(before, after);
    const double n = v.norm();
    if (n < 1e-12) return;  // a repeated pose makes no corner
    m_.length += n;
    if (previous_.size() > 0) {
      const double c = std::clamp(previous_.dot(v) / (previous_.norm() * n), -1.0, 1.0);
      m_.sharpest_corner = std::max(m_.sharpest_corner, std::acos(c) * kRadToDeg);
    }
    previous_ = v;
  }
  const PathMetrics& metrics() const { return m_; }

 private:
  PathMetrics m_;
  VecX previous_;
};
}  // namespace

PathMetrics measure_path(const rig::Skeleton& skeleton, const std::vector<VecX>& path, double stop_above) {
  PathMeasure measure;
  std::vector<Quat> before = path.empty() ? std::vector<Quat>{} : local_rotations(skeleton, path.front()), after;
  for (size_t k = 1; k < path.size() && measure.metrics().sharpest_corner <= stop_above; ++k) {
    after = local_rotations(skeleton, path[k]);
    measure.step(before, after);
    before.swap(after);
  }
  return measure.metrics();
}

PathMetrics measure_rotations(const std::vector<std::vector<Quat>>& poses) {
  PathMeasure measure;
  for (size_t k = 1; k < poses.size(); ++k) measure.step(poses[k - 1], poses[k]);
  return measure.metrics();
}

}  // namespace untangle::solver

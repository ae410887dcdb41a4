#include "solver/clip_smoothness.h"

#include <algorithm>
#include <cmath>

namespace untangle::solver {

namespace {

// The rotation from a to b as a rotation vector in a's frame (radians), the short way round.
Vec3 turn_between(const Quat& a, const Quat& b) {
  Quat d = a.conjugate() * b;
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();  // the short way round
  const Eigen::AngleAxisd turn(d.normalized());
  return turn.angle() * turn.axis();
}

}  // namespace

std::vector<Quat> sample_clip(const rig::KeyedMotion& clip, double t) {
  const std::vector<double>& times = clip.times;
  if (t <= times.front()) return clip.rotation.front();
  if (t >= times.back()) return clip.rotation.back();
  const size_t i = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  if (clip.interpolation == rig::KeyInterpolation::kStep) return clip.rotation[i];
  const double u = (t - times[i]) / (times[i + 1] - times[i]);
  std::vector<Quat> out(clip.rotation[i].size());
  for (size_t j = 0; j < out.size(); ++j) out[j] = clip.rotation[i][j].slerp(u, clip.rotation[i + 1][j]).normalized();
  return out;
}

ClipSmoothness measure_smoothness(const rig::KeyedMotion& clip, double ta, double tb, double floor) {
  ClipSmoothness out;
  if (clip.times.empty() || !(tb >= ta)) return out;
  const int pieces = std::max(1, static_cast<int>(std::ceil((tb - ta) * kSmoothnessRate)));
  const double h = (tb - ta) / pieces > 0.0 ? (tb - ta) / pieces : 1.0 / kSmoothnessRate;
  // Samples ta - h ... tb + h.
  std::vector<std::vector<Quat>> at;
  for (int i = -1; i <= pieces + 1; ++i) at.push_back(sample_clip(clip, ta + i * h));
  const size_t joints = at.front().size();
  for (size_t j = 0; j < joints; ++j) {
    Vec3 last_change = Vec3::Zero();  // the last velocity change above the floor
    Vec3 before_previous = Vec3::Zero(), previous = turn_between(at[0][j], at[1][j]) / h;
    for (size_t i = 1; i + 1 < at.size(); ++i) {
      const Vec3 velocity = turn_between(at[i][j], at[i + 1][j]) / h;
      const Vec3 change = velocity - previous;
      // A key between two samples splits its turn over two changes: the corner spans both.
      if (i >= 2) out.sharpest_corner = std::max(out.sharpest_corner, (velocity - before_previous).norm());
      out.sharpest_corner = std::max(out.sharpest_corner, change.norm());
      if (change.norm() > floor) {
        if (last_change.dot(change) < 0.0) ++out.jitter;
        last_change = change;
      }
      before_previous = previous;
      previous = velocity;
    }
  }
  return out;
}

}  // namespace untangle::solver

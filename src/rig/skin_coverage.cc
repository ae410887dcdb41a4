#include "rig/skin_coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rig/segment_distance.h"

namespace untangle::rig {

namespace {

// Distance from p to the segment [a, b].
double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

}  // namespace

SkinCoverage skin_coverage(const Skeleton& skeleton, const Body& body, const SkinMesh& skin) {
  SkinCoverage out;
  if (body.segments.empty() || skin.empty()) return out;
  JointFrames rest;
  forward_kinematics(skeleton, rest_pose(skeleton), rest);
  std::vector<Vec3> a(body.segments.size()), b(body.segments.size());
  for (size_t s = 0; s < body.segments.size(); ++s) {
    a[s] = segment_start(rest, body.segments[s]);
    b[s] = segment_end(rest, body.segments[s]);
  }
  std::vector<double> distance;
  int outside = 0;
  for (size_t v = 0; v < skin.positions.size(); ++v) {
    if (v < skin.weights.size() && skin.weights[v].sum() <= 0.0) continue;
    // Signed: negative inside a capsule. The nearest surface is the least of them.
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t s = 0; s < body.segments.size(); ++s)
      nearest = std::min(nearest, point_segment_distance(skin.positions[v], a[s], b[s]) - body.segments[s].radius);
    if (nearest > kCoverageSlack) ++outside;
    distance.push_back(std::abs(nearest));
  }
  out.vertices = static_cast<int>(distance.size());
  if (distance.empty()) return out;
  out.outside_fraction = static_cast<double>(outside) / static_cast<double>(distance.size());
  std::nth_element(distance.begin(), distance.begin() + distance.size() / 2, distance.end());
  out.median_distance = distance[distance.size() / 2];
  return out;
}

}  // namespace untangle::rig

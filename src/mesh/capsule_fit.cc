#include "mesh/capsule_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "rig/forward_kinematics.h"

namespace untangle::mesh {

namespace {

// Below this weight no joint dominates a vertex: blended vertices at the joints belong to no
// single segment and would pull radii towards the joint's bulge.
constexpr double kDominantWeight = 0.5;
// Segments shorter than this have no axis to measure from.
constexpr double kMinSegmentLength = 1e-6;

// The joint that owns vertex v, or -1 when none has weight >= kDominantWeight.
int dominant_joint(const rig::SkinMesh& skin, size_t v, int joint_count) {
  if (v >= skin.joints.size() || v >= skin.weights.size()) return -1;
  for (int k = 0; k < 4; ++k) {
    const double w = skin.weights[v][k];
    const int j = skin.joints[v][k];
    if (w >= kDominantWeight && j >= 0 && j < joint_count) return j;
  }
  return -1;
}

// Parameter t of p's projection onto segment [a, b] (unclamped) and the distance to the segment.
struct Projection {
  double t = 0.0;
  double axis_distance = 0.0;     // to the infinite line
  double segment_distance = 0.0;  // to the segment (clamped), to pick the nearest sibling
};

Projection project(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  Projection out;
  out.t = (p - a).dot(d) / d.squaredNorm();
  out.axis_distance = (p - (a + out.t * d)).norm();
  out.segment_distance = (p - (a + std::clamp(out.t, 0.0, 1.0) * d)).norm();
  return out;
}

// Linear-interpolated quantile of `values` (which it reorders).
double quantile(std::vector<double>& values, double fraction) {
  std::sort(values.begin(), values.end());
  const double pos = fraction * static_cast<double>(values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  const double f = pos - static_cast<double>(lo);
  return values[lo] * (1.0 - f) + values[hi] * f;
}

std::string format_metres(double r) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f m", r);
  return buf;
}

// Quantile of `values` where each value counts with its weight: the value at which the cumulative
// weight (each sample centred on its own weight) reaches `fraction` of the total, interpolated.
double weighted_quantile(std::vector<std::pair<double, double>>& samples, double fraction) {
  std::sort(samples.begin(), samples.end());
  double total = 0.0;
  for (const auto& s : samples) total += s.second;
  const double goal = fraction * total;
  double before = 0.0, prev_mid = 0.0, prev_value = samples.front().first;
  for (size_t k = 0; k < samples.size(); ++k) {
    const double mid = before + 0.5 * samples[k].second;
    if (mid >= goal) {
      if (k == 0 || mid <= prev_mid) return samples[k].first;
      const double f = (goal - prev_mid) / (mid - prev_mid);
      return prev_value * (1.0 - f) + samples[k].first * f;
    }
    before += samples[k].second;
    prev_mid = mid;
    prev_value = samples[k].first;
  }
  return samples.back().first;
}

}  // namespace

std::vector<double> fit_capsule_radii(const rig::Skeleton& skeleton, const rig::SkinMesh& skin,
                                      std::vector<std::string>* notes) {
  return fit_capsule_radii_weighted(skeleton, skin, {}, notes);
}

std::vector<double> fit_capsule_radii_weighted(const rig::Skeleton& skeleton, const rig::SkinMesh& skin,
                                               const std::vector<double>& vertex_weight,
                                               std::vector<std::string>* notes) {
  const bool weighted = !vertex_weight.empty();
  const int n = skeleton.joint_count();
  std::vector<double> radii(n, -1.0);
  if (n == 0) return radii;
  // Bind pose = rest pose: the skin's vertices surround the bones at q = 0.
  const std::vector<Vec3> position = rig::joint_positions(skeleton, rig::rest_pose(skeleton));

  // Distances from each child segment's axis of the vertices assigned to it.
  std::vector<std::vector<double>> distances(n);
  std::vector<std::vector<std::pair<double, double>>> samples(n);  // (distance, vertex weight)
  for (size_t v = 0; v < skin.positions.size(); ++v) {
    const int owner = dominant_joint(skin, v, n);
    if (owner < 0) continue;
    const Vec3& p = skin.positions[v];
    if (!p.allFinite()) continue;
    int best_child = -1;
    Projection best;
    for (const int c : skeleton.children(owner)) {
      if ((position[c] - position[owner]).norm() < kMinSegmentLength) continue;
      const Projection pr = project(p, position[owner], position[c]);
      if (best_child < 0 || pr.segment_distance < best.segment_distance) {
        best_child = c;
        best = pr;
      }
    }
    // Vertices past either end (the cap of a hand, the crotch) measure the joint, not the bone.
    if (best_child < 0 || best.t < 0.0 || best.t > 1.0) continue;
    distances[best_child].push_back(best.axis_distance);
    const double w = weighted && v < vertex_weight.size() ? std::max(0.0, vertex_weight[v]) : 1.0;
    samples[best_child].push_back({best.axis_distance, w});
  }

  for (int c = 1; c < n; ++c) {
    const std::string& name = skeleton.joint(c).name;
    const double length = skeleton.joint(c).offset.norm();
    if (distances[c].empty()) {
      if (notes && length >= kMinSegmentLength)
        notes->push_back("segment to '" + name + "': no skin vertex supports it, no radius fitted");
      continue;
    }
    double total_weight = 0.0;
    for (const auto& sample : samples[c]) total_weight += sample.second;
    // Without weights (or where none of the segment's vertices lies on a triangle) every vertex counts once.
    const double raw = weighted && total_weight > 0.0 ? weighted_quantile(samples[c], kRadiusQuantile)
                                                      : quantile(distances[c], kRadiusQuantile);
    const double hi = std::max(kMinFittedRadius, kMaxRadiusPerLength * length);
    const double r = std::clamp(raw, kMinFittedRadius, hi);
    if (notes && r != raw)
      notes->push_back("segment to '" + name + "': fitted radius " + format_metres(raw) + " clamped to " +
                       format_metres(r));
    radii[c] = r;
  }
  return radii;
}

}  // namespace untangle::mesh

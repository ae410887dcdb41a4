#include "mesh/capsule_fit.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "rig/body.h"
#include "rig/forward_kinematics.h"

namespace untangle::mesh {

namespace {

// Segments shorter than this have no axis to measure from.
constexpr double kMinSegmentLength = 1e-6;

// Below this weight no joint dominates a vertex: blended vertices at the joints belong to no
// single capsule and would pull radii towards the joint's bulge.
constexpr double kDominantWeight = 0.5;
// A segment that no vertex's dominant joint supports is measured on the vertices its joint moves
// by at least this much (see Fitter::fit_blended).
constexpr double kBlendedWeight = 0.25;

// The joint that owns vertex v, or -1 when none has weight >= kDominantWeight.
int owner_joint(const rig::SkinMesh& skin, size_t v, int joint_count) {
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


// The radius a set of (distance, weight) samples gives: the weighted quantile, or the plain one
// when no sample has weight.
double radius_of(std::vector<std::pair<double, double>>& samples) {
  double total = 0.0;
  for (const auto& sample : samples) total += sample.second;
  if (total > 0.0) return weighted_quantile(samples, kRadiusQuantile);
  std::vector<double> plain;
  for (const auto& sample : samples) plain.push_back(sample.first);
  return quantile(plain, kRadiusQuantile);
}

// One joint's share of the fit. `pool` holds its own vertices plus those merged up from children
// that carry no capsule. Returns false when the joint carries no capsule either, so that the
// caller merges the pool into the parent's.
struct Fitter {
  const rig::Skeleton& skeleton;
  const rig::SkinMesh& skin;
  const std::vector<double>& weight;  // per vertex, or empty
  const rig::JointFrames& rest;
  double min_length;
  CapsuleFit& fit;
  std::vector<std::string>* notes;

  double weight_of(int v) const { return weight.empty() ? 1.0 : std::max(0.0, weight[v]); }

  // The children whose segments from j may get a capsule. A fixed child moves no skin (an end
  // bone, a socket): the joint's skin ends in a tip instead.
  std::vector<int> candidates_of(int j) const {
    std::vector<int> out;
    for (const int c : skeleton.children(j))
      if (!skeleton.joint(c).fixed && skeleton.joint(c).offset.norm() >= std::max(min_length, kMinSegmentLength))
        out.push_back(c);
    return out;
  }

  // A segment whose joint dominates too little skin beside it (a short spine link, the neck, where
  // weights blend across three joints) is measured on the skin that joint moves at all, so that
  // the trunk has no gap a forearm could pass through unseen.
  void fit_blended(int j) {
    const std::vector<int> all = candidates_of(j);
    if (std::all_of(all.begin(), all.end(), [&](int c) { return fit.radius[c] >= 0.0; })) return;
    std::vector<std::vector<std::pair<double, double>>> samples(all.size());
    for (size_t v = 0; v < skin.positions.size(); ++v) {
      bool moved = false;
      for (int k = 0; k < 4 && v < skin.weights.size(); ++k)
        moved = moved || (skin.joints[v][k] == j && skin.weights[v][k] >= kBlendedWeight);
      if (!moved || !skin.positions[v].allFinite()) continue;
      int best = -1;
      Projection nearest;
      for (size_t k = 0; k < all.size(); ++k) {
        const Projection pr = project(skin.positions[v], rest.position[j], rest.position[all[k]]);
        if (best < 0 || pr.segment_distance < nearest.segment_distance) best = static_cast<int>(k), nearest = pr;
      }
      if (best >= 0 && nearest.t >= 0.0 && nearest.t <= 1.0)
        samples[best].push_back({nearest.axis_distance, weight_of(static_cast<int>(v))});
    }
    for (size_t k = 0; k < all.size(); ++k)
      if (fit.radius[all[k]] < 0.0 && static_cast<int>(samples[k].size()) >= kMinSupportingVertices)
        fit.radius[all[k]] = std::max(kMinFittedRadius, radius_of(samples[k]));
  }

  bool fit_segments(int j, const std::vector<int>& pool) {
    std::vector<int> candidates = candidates_of(j);
    // Give each vertex to its nearest segment; drop segments that too few vertices lie beside
    // (helpers placed away from the skin) and share their vertices out again.
    std::vector<std::vector<std::pair<double, double>>> samples;
    for (;;) {
      samples.assign(candidates.size(), {});
      for (const int v : pool) {
        int best = -1;
        Projection nearest;
        for (size_t k = 0; k < candidates.size(); ++k) {
          const Projection pr = project(skin.positions[v], rest.position[j], rest.position[candidates[k]]);
          if (best < 0 || pr.segment_distance < nearest.segment_distance) best = static_cast<int>(k), nearest = pr;
        }
        // Vertices past either end (the cap of a hand, the crotch) measure the joint, not the bone.
        if (best >= 0 && nearest.t >= 0.0 && nearest.t <= 1.0) samples[best].push_back({nearest.axis_distance, weight_of(v)});
      }
      std::vector<int> kept;
      for (size_t k = 0; k < candidates.size(); ++k)
        if (static_cast<int>(samples[k].size()) >= kMinSupportingVertices) kept.push_back(candidates[k]);
      if (kept.size() == candidates.size()) break;
      candidates = kept;
    }
    for (size_t k = 0; k < candidates.size(); ++k)
      fit.radius[candidates[k]] = std::max(kMinFittedRadius, radius_of(samples[k]));
    return !candidates.empty();
  }

  // A capsule from the joint's origin toward the centre of its skin, as far as the skin reaches.
  bool fit_tip(int j, const std::vector<int>& pool) {
    if (static_cast<int>(pool.size()) < kMinSupportingVertices) return false;
    const Vec3 origin = rest.position[j];
    Vec3 centre = Vec3::Zero();
    double total = 0.0;
    for (const int v : pool) {
      const double w = std::max(weight_of(v), 1e-12);
      centre += w * skin.positions[v];
      total += w;
    }
    centre /= total;
    Vec3 direction = centre - origin;
    const int parent = skeleton.joint(j).parent;
    if (direction.norm() < kMinSegmentLength && parent >= 0) direction = origin - rest.position[parent];
    if (direction.norm() < kMinSegmentLength) return false;
    direction.normalize();
    std::vector<std::pair<double, double>> along, around;
    for (const int v : pool) {
      const Vec3 d = skin.positions[v] - origin;
      const double t = d.dot(direction);
      if (t < 0.0) continue;
      along.push_back({t, weight_of(v)});
      around.push_back({(d - t * direction).norm(), weight_of(v)});
    }
    if (static_cast<int>(along.size()) < kMinSupportingVertices) return false;
    double total_along = 0.0;
    for (const auto& a : along) total_along += a.second;
    const double reach = total_along > 0.0 ? weighted_quantile(along, kTipExtentQuantile) : [&] {
      std::vector<double> plain;
      for (const auto& a : along) plain.push_back(a.first);
      return quantile(plain, kTipExtentQuantile);
    }();
    const double radius = std::max(kMinFittedRadius, radius_of(around));
    // The cap's round end supplies the last radius of the reach.
    const double length = reach - radius;
    if (length < std::max(min_length, kMinSegmentLength)) return false;
    fit.tip[j] = rest.rotation[j].transpose() * (length * direction);
    fit.tip_radius[j] = radius;
    return true;
  }
};

}  // namespace

CapsuleFit fit_capsules(const rig::Skeleton& skeleton, const rig::SkinMesh& skin, const std::vector<double>& vertex_weight,
                        double min_length, std::vector<std::string>* notes) {
  const int n = skeleton.joint_count();
  CapsuleFit fit;
  fit.radius.assign(n, -1.0);
  fit.tip.assign(n, Vec3::Zero());
  fit.tip_radius.assign(n, -1.0);
  if (n == 0) return fit;
  // Bind pose = rest pose: the skin's vertices surround the bones at q = 0.
  rig::JointFrames rest;
  rig::forward_kinematics(skeleton, rig::rest_pose(skeleton), rest);
  // A weight vector whose entries are all 0 says nothing: count every vertex once instead.
  bool any_weight = false;
  for (const double w : vertex_weight) any_weight = any_weight || w > 0.0;
  static const std::vector<double> kNone;
  const std::vector<double>& weight = any_weight ? vertex_weight : kNone;

  std::vector<std::vector<int>> pool(n);
  for (size_t v = 0; v < skin.positions.size(); ++v) {
    const int owner = owner_joint(skin, v, n);
    if (owner >= 0 && skin.positions[v].allFinite()) pool[owner].push_back(static_cast<int>(v));
  }
  Fitter fitter{skeleton, skin, weight, rest, min_length, fit, notes};
  // Children before parents, so that a joint's pool already holds what its children merged up.
  for (int j = n - 1; j >= 0; --j) {
    if (pool[j].empty()) continue;
    if (fitter.fit_segments(j, pool[j])) continue;
    if (fitter.fit_tip(j, pool[j])) continue;
    const int parent = skeleton.joint(j).parent;
    if (parent >= 0) pool[parent].insert(pool[parent].end(), pool[j].begin(), pool[j].end());
  }
  for (int j = 0; j < n; ++j)
    if (fit.tip_radius[j] < 0.0) fitter.fit_blended(j);
  if (notes)
    for (int c = 1; c < n; ++c)
      if (fit.radius[c] < 0.0 && !skeleton.joint(c).fixed && skeleton.joint(c).offset.norm() >= std::max(min_length, kMinSegmentLength))
        notes->push_back("segment " + rig::segment_name(skeleton, skeleton.joint(c).parent, c) + ": fewer than " +
                         std::to_string(kMinSupportingVertices) + " skin vertices beside it, no radius fitted");
  return fit;
}

std::vector<double> fit_capsule_radii(const rig::Skeleton& skeleton, const rig::SkinMesh& skin,
                                      std::vector<std::string>* notes) {
  return fit_capsule_radii_weighted(skeleton, skin, {}, notes);
}

std::vector<double> fit_capsule_radii_weighted(const rig::Skeleton& skeleton, const rig::SkinMesh& skin,
                                               const std::vector<double>& vertex_weight,
                                               std::vector<std::string>* notes) {
  return fit_capsules(skeleton, skin, vertex_weight, 0.0, notes).radius;
}

}  // namespace untangle::mesh

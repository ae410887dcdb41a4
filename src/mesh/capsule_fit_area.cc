// The area-weighted capsule fit: one-ring vertex areas over the triangles of the skin that make a
// manifold surface. Plain C++ on purpose: every command that reads a character fits capsules, so
// this file is on the load path of untangle-cli's solve and inspect commands, which must not load
// a mesh library to start (README "Module map").
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "mesh/capsule_fit.h"

namespace untangle::mesh {

namespace {

// Triangles added one by one to a surface that stays manifold the way a half-edge mesh keeps it
// (OpenMesh's TriMesh::add_face, which this replaced). A triangle is refused when
//  - one of its directed edges already bounds a triangle: a third face on an edge, or a neighbour
//    facing the other way;
//  - one of its corners is already closed all round by a fan of triangles;
//  - it would close the fan at one of its corners while that corner has other fans (a pinched
//    vertex, the two cones of an hourglass).
// Triangles are taken in order, so which one of a clashing pair is refused is the later one.
class ManifoldSurface {
 public:
  explicit ManifoldSurface(size_t vertex_count) : edges_at_(vertex_count, 0), open_edges_at_(vertex_count, 0) {}

  // Adds the triangle t (indices in range and distinct); false when it is refused.
  bool add(const std::array<int, 3>& t) {
    for (int k = 0; k < 3; ++k) {
      const int prev = t[(k + 2) % 3], v = t[k], next = t[(k + 1) % 3];
      if (faced(v, next) >= 0) return false;
      if (edges_at_[v] > 0 && open_edges_at_[v] == 0) return false;
      if (closes_a_fan(prev, v, next) && open_edges_at_[v] > kEdgesOfOneOpenFan) return false;
    }
    for (int k = 0; k < 3; ++k) face(t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
    return true;
  }

 private:
  // An open fan of triangles round a vertex is bounded by two edges with a triangle on one side.
  static constexpr int kEdgesOfOneOpenFan = 2;

  struct Edge {
    int third[2] = {-1, -1};  // the far corner of the triangle along low->high [0] and high->low [1]
  };
  static std::uint64_t key(int a, int b) {
    const auto lo = static_cast<std::uint64_t>(a < b ? a : b), hi = static_cast<std::uint64_t>(a < b ? b : a);
    return lo << 32 | hi;
  }
  static int side(int from, int to) { return from < to ? 0 : 1; }

  // The far corner of the triangle along from->to, or -1 when no triangle runs that way.
  int faced(int from, int to) const {
    const auto it = edges_.find(key(from, to));
    return it == edges_.end() ? -1 : it->second.third[side(from, to)];
  }

  // Whether the triangle prev->v->next would join the two ends of one open fan round v: both its
  // edges at v exist, and walking the fan from v->prev (across each triangle to its edge back into
  // v, then on to the triangle leaving v along that edge) ends at the edge next->v.
  bool closes_a_fan(int prev, int v, int next) const {
    if (faced(v, prev) < 0 || faced(next, v) < 0) return false;
    int along = prev;
    for (int steps = 0; steps < edges_at_[v]; ++steps) {
      const int back = faced(v, along);  // the triangle v->along->back comes back into v from `back`
      if (back < 0) return false;         // the fan ended at an edge whose far side is open
      if (back == next) return true;
      along = back;
    }
    return false;
  }

  void face(int from, int to, int third) {
    const auto [it, is_new] = edges_.emplace(key(from, to), Edge{});
    if (is_new) {
      ++edges_at_[from];
      ++edges_at_[to];
      ++open_edges_at_[from];
      ++open_edges_at_[to];
    } else {  // the second side of the edge: it is inside the surface now
      --open_edges_at_[from];
      --open_edges_at_[to];
    }
    it->second.third[side(from, to)] = third;
  }

  std::unordered_map<std::uint64_t, Edge> edges_;
  std::vector<int> edges_at_;       // #vertices: edges at each vertex
  std::vector<int> open_edges_at_;  // #vertices: edges at each vertex with a triangle on one side only
};

}  // namespace

std::vector<double> vertex_ring_areas(const rig::SkinMesh& skin, int* refused_faces) {
  if (refused_faces) *refused_faces = 0;
  const int count = static_cast<int>(skin.positions.size());
  ManifoldSurface surface(skin.positions.size());
  std::vector<double> area(skin.positions.size(), 0.0);
  int faces = 0, refused = 0;
  for (const auto& t : skin.triangles) {
    if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= count || t[1] >= count || t[2] >= count) continue;
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    // A refused triangle's area is lost to the weights, which only lowers the say of a few
    // vertices of a broken mesh.
    if (!surface.add(t)) {
      ++refused;
      continue;
    }
    ++faces;
    const Vec3& p0 = skin.positions[t[0]];
    const double a = 0.5 * (skin.positions[t[1]] - p0).cross(skin.positions[t[2]] - p0).norm();
    if (!std::isfinite(a)) continue;
    for (int k = 0; k < 3; ++k) area[t[k]] += a / 3.0;
  }
  if (refused_faces) *refused_faces = refused;
  if (faces == 0) return {};
  return area;
}

std::vector<double> fit_capsule_radii_area_weighted(const rig::Skeleton& skeleton, const rig::SkinMesh& skin,
                                                    std::vector<std::string>* notes, int* refused_faces) {
  return fit_capsule_radii_weighted(skeleton, skin, vertex_ring_areas(skin, refused_faces), notes);
}

CapsuleFit fit_capsules_area_weighted(const rig::Skeleton& skeleton, const rig::SkinMesh& skin, double min_length,
                                      std::vector<std::string>* notes, int* refused_faces) {
  return fit_capsules(skeleton, skin, vertex_ring_areas(skin, refused_faces), min_length, notes);
}

}  // namespace untangle::mesh

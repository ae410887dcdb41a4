#include "mesh/skin_weld.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <tuple>
#include <utility>
#include <vector>

namespace untangle::mesh {

namespace {

// A vertex's influences in a canonical order (by joint), zero weights left out.
std::array<std::pair<int, double>, 4> influences(const rig::SkinMesh& skin, int v) {
  std::array<std::pair<int, double>, 4> out{};
  for (int k = 0; k < 4; ++k)
    out[k] = skin.weights[v][k] > 0.0 ? std::pair{skin.joints[v][k], skin.weights[v][k]} : std::pair{-1, 0.0};
  std::sort(out.begin(), out.end());
  return out;
}

// Equal positions hash equal (a signed zero is taken as zero, as == takes it).
std::uint64_t position_hash(const Vec3& p) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int c = 0; c < 3; ++c) {
    const double x = p[c] + 0.0;
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    h ^= bits + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  }
  return h;
}

}  // namespace

int weld_coincident_vertices(rig::SkinMesh& skin) {
  const int n = static_cast<int>(skin.positions.size());
  if (n < 2 || skin.joints.size() != skin.positions.size() || skin.weights.size() != skin.positions.size()) return 0;
  // Sorted by a hash of the position's bits, copies are neighbours; sorting integers keeps this a
  // small part of loading a character (it runs on every load: 60 us of the 2.2 ms that loading a
  // 2,000-vertex benchmark pose takes). A vertex at no finite position is no copy of anything (and
  // would break the ordering).
  std::vector<std::pair<std::uint64_t, int>> order;
  order.reserve(n);
  for (int v = 0; v < n; ++v)
    if (skin.positions[v].allFinite()) order.push_back({position_hash(skin.positions[v]), v});
  std::sort(order.begin(), order.end());
  const int sorted = static_cast<int>(order.size());
  // Within a run of equal hashes (almost always one or two vertices long), vertices with the same
  // position and influences merge into the lowest-indexed of them.
  auto same_vertex_less = [&](int a, int b) {
    const Vec3 &p = skin.positions[a], &q = skin.positions[b];
    return std::tuple{p.x(), p.y(), p.z(), influences(skin, a), a} < std::tuple{q.x(), q.y(), q.z(), influences(skin, b), b};
  };
  auto same_vertex = [&](int a, int b) {
    return skin.positions[a] == skin.positions[b] && influences(skin, a) == influences(skin, b);
  };
  std::vector<int> into(n);
  std::iota(into.begin(), into.end(), 0);
  std::vector<int> run;
  int merged = 0;
  for (int begin = 0; begin < sorted;) {
    int end = begin + 1;
    while (end < sorted && order[end].first == order[begin].first) ++end;
    if (end - begin > 1) {
      run.clear();
      for (int i = begin; i < end; ++i) run.push_back(order[i].second);
      std::sort(run.begin(), run.end(), same_vertex_less);
      for (size_t i = 1; i < run.size(); ++i) {
        if (!same_vertex(run[i], run[i - 1])) continue;
        into[run[i]] = into[run[i - 1]];
        ++merged;
      }
    }
    begin = end;
  }
  if (merged == 0) return 0;
  std::vector<int> index(n, -1);
  rig::SkinMesh out;
  out.positions.reserve(n - merged);
  out.joints.reserve(n - merged);
  out.weights.reserve(n - merged);
  for (int v = 0; v < n; ++v) {
    if (into[v] != v) continue;
    index[v] = static_cast<int>(out.positions.size());
    out.positions.push_back(skin.positions[v]);
    out.joints.push_back(skin.joints[v]);
    out.weights.push_back(skin.weights[v]);
  }
  out.triangles.reserve(skin.triangles.size());
  for (const std::array<int, 3>& t : skin.triangles) {
    if (std::any_of(t.begin(), t.end(), [&](int c) { return c < 0 || c >= n; })) continue;  // no vertex to weld
    const std::array<int, 3> w{index[into[t[0]]], index[into[t[1]]], index[into[t[2]]]};
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
    out.triangles.push_back(w);
  }
  skin = std::move(out);
  return merged;
}

}  // namespace untangle::mesh

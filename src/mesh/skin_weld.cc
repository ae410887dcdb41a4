#include "mesh/skin_weld.h"

#include <algorithm>
#include <array>
#include <numeric>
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

}  // namespace

int weld_coincident_vertices(rig::SkinMesh& skin) {
  const int n = static_cast<int>(skin.positions.size());
  if (n < 2 || skin.joints.size() != skin.positions.size() || skin.weights.size() != skin.positions.size()) return 0;
  auto position_less = [&](int a, int b) {
    const Vec3 &p = skin.positions[a], &q = skin.positions[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    return p.z() < q.z();
  };
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), position_less);
  // Within a run of equal positions (almost always one or two vertices long), vertices with the
  // same influences merge into the lowest-indexed of them.
  std::vector<int> into(n);
  std::iota(into.begin(), into.end(), 0);
  int merged = 0;
  for (int begin = 0; begin < n;) {
    int end = begin + 1;
    while (end < n && !position_less(order[begin], order[end])) ++end;
    if (end - begin > 1) {
      std::sort(order.begin() + begin, order.begin() + end,
                [&](int a, int b) { return std::pair{influences(skin, a), a} < std::pair{influences(skin, b), b}; });
      for (int i = begin + 1; i < end; ++i) {
        const int previous = order[i - 1];
        if (influences(skin, order[i]) != influences(skin, previous)) continue;
        into[order[i]] = into[previous];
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

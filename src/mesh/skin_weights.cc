#include "mesh/skin_weights.h"

// OpenMesh wants its IO header before the mesh headers (../shared/BUILD-NOTES.md).
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace untangle::mesh {

namespace {

struct Traits : OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
  VertexAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::PrevHalfedge);
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;

Vec3 to_eigen(const OpenMesh::Vec3d& v) { return Vec3(v[0], v[1], v[2]); }

double segment_distance(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

// Builds the OpenMesh mesh; faces OpenMesh refuses (non-manifold) or of no area are counted.
void build(const SurfaceMesh& s, TriMesh& m, SkinningReport& report) {
  std::vector<TriMesh::VertexHandle> v;
  v.reserve(s.points.size());
  for (const Vec3& p : s.points) v.push_back(m.add_vertex(TriMesh::Point(p.x(), p.y(), p.z())));
  for (const auto& t : s.triangles) {
    const Vec3 n = (s.points[t[1]] - s.points[t[0]]).cross(s.points[t[2]] - s.points[t[0]]);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || n.norm() < 1e-14) {
      ++report.dropped_faces;
      continue;
    }
    if (!m.add_face(v[t[0]], v[t[1]], v[t[2]]).is_valid()) ++report.dropped_faces;
  }
  for (const auto vh : m.vertices())
    if (m.is_isolated(vh)) {
      m.delete_vertex(vh, false);
      ++report.removed_vertices;
    }
  m.garbage_collection();
}

}  // namespace

SkinningReport skin_surface(const SurfaceMesh& surface, CharacterModel& model, const SkinningOptions& o) {
  SkinningReport report;
  TriMesh m;
  build(surface, m, report);
  m.update_normals();

  const std::vector<Vec3> joint_pos = rest_positions(model.joints);
  const int joints = static_cast<int>(model.joints.size());
  const int n = static_cast<int>(m.n_vertices());
  // Raw weights: per carrying joint, the best of its segments, relative to the nearest capsule.
  std::vector<std::vector<double>> w(n, std::vector<double>(joints, 0.0));
  for (const auto vh : m.vertices()) {
    const Vec3 p = to_eigen(m.point(vh));
    std::vector<double> gap(joints, 1e9);
    double nearest = 1e9;
    for (int c = 1; c < joints; ++c) {
      const rig::Joint& child = model.joints[c];
      if (child.radius < 0.0) continue;
      const double d = segment_distance(joint_pos[child.parent], joint_pos[c], p) - child.radius;
      gap[child.parent] = std::min(gap[child.parent], d);
      nearest = std::min(nearest, d);
    }
    for (int j = 0; j < joints; ++j) {
      const double x = (gap[j] - nearest) / o.falloff;
      w[vh.idx()][j] = gap[j] < 1e8 ? std::exp(-x * x) : 0.0;
    }
  }
  // Diffusion over the mesh's one-rings: weights then change gradually along the surface rather
  // than along straight-line distance, which would leak across a thin gap (thigh to thigh).
  for (int round = 0; round < o.diffusion_rounds; ++round) {
    std::vector<std::vector<double>> next = w;
    for (const auto vh : m.vertices()) {
      int count = 0;
      std::vector<double> sum(joints, 0.0);
      for (const auto nb : m.vv_range(vh)) {
        for (int j = 0; j < joints; ++j) sum[j] += w[nb.idx()][j];
        ++count;
      }
      if (count == 0) continue;
      for (int j = 0; j < joints; ++j) next[vh.idx()][j] = 0.5 * w[vh.idx()][j] + 0.5 * sum[j] / count;
    }
    w.swap(next);
  }

  rig::SkinMesh& skin = model.skin;
  skin = rig::SkinMesh{};
  model.normals.clear();
  for (const auto vh : m.vertices()) {
    skin.positions.push_back(to_eigen(m.point(vh)));
    Vec3 normal = to_eigen(m.normal(vh));
    model.normals.push_back(normal.norm() > 0 ? normal.normalized() : Vec3::UnitY());
    std::vector<int> order(joints);
    std::iota(order.begin(), order.end(), 0);
    const std::vector<double>& wv = w[vh.idx()];
    // Largest four, ties to the lower index: deterministic.
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return wv[a] > wv[b]; });
    std::array<int, 4> ids{0, 0, 0, 0};
    Vec4 weights = Vec4::Zero();
    for (int k = 0; k < 4 && k < joints; ++k) {
      if (wv[order[k]] < 1e-3 * wv[order[0]]) break;  // negligible influences are left out
      ids[k] = order[k];
      weights[k] = wv[order[k]];
    }
    if (weights.sum() <= 0.0) {  // cannot happen (the nearest bone has weight 1); never unweighted
      ids = {0, 0, 0, 0};
      weights = Vec4(1, 0, 0, 0);
    }
    weights /= weights.sum();
    skin.joints.push_back(ids);
    skin.weights.push_back(weights);
  }
  for (const auto fh : m.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (const auto vh : m.fv_range(fh)) t[k++] = vh.idx();
    skin.triangles.push_back(t);
  }
  return report;
}

}  // namespace untangle::mesh

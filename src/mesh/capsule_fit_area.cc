// The area-weighted capsule fit: one-ring vertex areas from an OpenMesh TriMesh of the skin. The
// only file of untangle_mesh that includes OpenMesh (headers stay free of it).
// OpenMesh wants its IO header before the mesh headers (../shared/BUILD-NOTES.md).
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <cmath>

#include "mesh/capsule_fit.h"

namespace untangle::mesh {

namespace {

struct Traits : OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;

// OpenMesh tells of every face add_face refuses on its process-wide error stream ("PolyMeshT::
// add_face: complex edge"), which lands on stderr of every command that fits a broken skin, once
// per face. While it lives, this keeps that stream quiet; the caller counts the refusals instead.
// The stream's previous state comes back afterwards, so OpenMesh's other errors still show.
class QuietOpenMeshErrors {
 public:
  QuietOpenMeshErrors() : was_enabled_(omerr().is_enabled()) {
    omerr().flush();  // what was said before stays said
    omerr().disable();
  }
  ~QuietOpenMeshErrors() {
    omerr().flush();  // drops a refusal's unfinished line rather than printing it later
    if (was_enabled_) omerr().enable();
  }
  QuietOpenMeshErrors(const QuietOpenMeshErrors&) = delete;
  QuietOpenMeshErrors& operator=(const QuietOpenMeshErrors&) = delete;

 private:
  bool was_enabled_;
};

}  // namespace

std::vector<double> vertex_ring_areas(const rig::SkinMesh& skin, int* refused_faces) {
  if (refused_faces) *refused_faces = 0;
  const int count = static_cast<int>(skin.positions.size());
  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> handles;
  handles.reserve(skin.positions.size());
  for (const Vec3& p : skin.positions) handles.push_back(mesh.add_vertex(TriMesh::Point(p.x(), p.y(), p.z())));
  int faces = 0, refused = 0;
  {
    const QuietOpenMeshErrors quiet;
    for (const auto& t : skin.triangles) {
      if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= count || t[1] >= count || t[2] >= count) continue;
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
      // add_face refuses faces that would make the surface non-manifold; their area is lost to
      // the weights, which only lowers the say of a few vertices of a broken mesh.
      if (mesh.add_face(handles[t[0]], handles[t[1]], handles[t[2]]).is_valid())
        ++faces;
      else
        ++refused;
    }
  }
  if (refused_faces) *refused_faces = refused;
  if (faces == 0) return {};
  std::vector<double> area(skin.positions.size(), 0.0);
  for (const TriMesh::FaceHandle f : mesh.faces()) {
    TriMesh::Point p[3];
    int k = 0;
    for (const TriMesh::VertexHandle v : mesh.fv_range(f)) p[k++] = mesh.point(v);
    const double a = 0.5 * OpenMesh::cross(p[1] - p[0], p[2] - p[0]).norm();
    if (!std::isfinite(a)) continue;
    for (const TriMesh::VertexHandle v : mesh.fv_range(f)) area[v.idx()] += a / 3.0;
  }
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

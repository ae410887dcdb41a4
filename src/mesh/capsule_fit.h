#pragma once
// Capsule radii from a skinned surface, for characters whose file gives no `extras.radius`.
//
// The segment of joint c runs from parent(c)'s origin to c's origin in the rest pose (q = 0) and is
// carried by parent(c)'s frame, so the skin that surrounds it is the skin that parent(c) moves: the
// vertices whose dominant weight (>= 0.5) is on parent(c). When parent(c) has several children
// (hips, chest) each such vertex goes to the nearest of those child segments.
#include <string>
#include <vector>

#include "rig/skeleton.h"
#include "rig/skin.h"

namespace untangle::mesh {

// Smallest radius fitted (metres): thinner capsules only come from a few stray vertices.
constexpr double kMinFittedRadius = 0.005;
// Largest radius as a fraction of the segment length: a fatter capsule would swallow its neighbours.
constexpr double kMaxRadiusPerLength = 0.5;
// Which distance from the axis counts as the radius: a high quantile follows the surface but
// ignores the few vertices of a neighbouring limb that carry the same dominant joint.
constexpr double kRadiusQuantile = 0.75;

// Per joint c (the child end of the segment parent(c) -> c): the fitted radius, or -1 where no
// vertex supports the segment (the root, zero-length segments, bones without dominant skin).
// Only vertices whose projection onto the axis falls within the segment count. Radii are clamped
// to [kMinFittedRadius, kMaxRadiusPerLength * segment length]. `notes` (optional) receives one line
// per clamped or unsupported segment.
std::vector<double> fit_capsule_radii(const rig::Skeleton& skeleton, const rig::SkinMesh& skin,
                                      std::vector<std::string>* notes);

// The same fit with each vertex counting with `vertex_weight[v]` in the quantile (empty: every
// vertex counts once). Vertices of weight 0 make no difference, except that a segment whose
// vertices all weigh 0 falls back to counting each of them once.
std::vector<double> fit_capsule_radii_weighted(const rig::Skeleton& skeleton, const rig::SkinMesh& skin,
                                               const std::vector<double>& vertex_weight,
                                               std::vector<std::string>* notes);

// Each vertex's one-ring area (a third of the area of every triangle around it), computed on an
// OpenMesh TriMesh built from the skin's positions and triangles; 0 for vertices on no triangle.
// Empty when the skin has no usable triangle. Triangles the TriMesh refuses because they would
// make it non-manifold (a third face on an edge, a complex vertex) add no area; `refused_faces`
// (optional) receives how many there were, and OpenMesh prints nothing about them. Degenerate
// triangles and triangles with an index out of range are skipped before OpenMesh and not counted.
std::vector<double> vertex_ring_areas(const rig::SkinMesh& skin, int* refused_faces = nullptr);

// fit_capsule_radii with every vertex weighted by its one-ring area, so that densely tessellated
// regions do not outvote sparse ones; a skin without triangles is fitted as fit_capsule_radii does.
// This is the fit the glTF reader uses for radii a file does not give. `refused_faces` as for
// vertex_ring_areas: how many triangles of a non-manifold skin did not weigh in.
std::vector<double> fit_capsule_radii_area_weighted(const rig::Skeleton& skeleton, const rig::SkinMesh& skin,
                                                    std::vector<std::string>* notes, int* refused_faces = nullptr);

}  // namespace untangle::mesh

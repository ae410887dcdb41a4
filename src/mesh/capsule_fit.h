#pragma once
// Capsules from a skinned surface, for characters whose file gives no `extras.radius`.
//
// The segment of joint c runs from parent(c)'s origin to c's origin in the rest pose (q = 0) and is
// carried by parent(c)'s frame, so the skin around it is the skin parent(c) moves: the vertices
// whose strongest weight is on parent(c), each given to the nearest of parent(c)'s segments.
// Segments into fixed joints (end bones, sockets: they move no skin) are not fitted. A joint that
// carries no segment long enough to keep (a head, a hand whose fingers are all tiny, a foot) gets a
// tip capsule that reaches the end of its skin instead; the skin of joints that carry neither is
// merged into their parent's capsules.
#include <string>
#include <vector>

#include "core/types.h"
#include "rig/skeleton.h"
#include "rig/skin.h"

namespace untangle::mesh {

// Smallest radius fitted (metres): thinner capsules only come from a few stray vertices.
constexpr double kMinFittedRadius = 0.005;
// Which distance from the axis counts as the radius: a high quantile follows the surface but
// ignores the few vertices of a neighbouring limb that carry the same dominant joint. There is no
// upper bound tied to the segment's length: a torso is far wider than its spine segments are long.
constexpr double kRadiusQuantile = 0.75;
// How far along its direction a tip capsule's surface reaches: this quantile of the skin's extent,
// so that a few far vertices (a ponytail, a hat brim) do not stretch it.
constexpr double kTipExtentQuantile = 0.97;
// A segment needs at least this many of its joint's vertices beside it to be fitted: fewer means
// the child is a helper placed away from the mesh (an IK pole or target), not a bone in it.
constexpr int kMinSupportingVertices = 4;

struct CapsuleFit {
  std::vector<double> radius;      // #joints: radius of the segment parent(c) -> c; -1 where none was fitted
  std::vector<Vec3> tip;           // #joints: tip capsule's far end in the joint's frame (metres)
  std::vector<double> tip_radius;  // #joints: -1 where the joint gets no tip capsule
};

// The fit. Segments (and tips) shorter than min_length (metres) are not fitted: their skin goes to
// the neighbouring capsules. vertex_weight[v] is how much vertex v counts (empty: every vertex once;
// a segment whose vertices all weigh 0 falls back to counting each once). Only vertices whose
// projection falls within a segment measure its radius. Radii are at least kMinFittedRadius.
// `notes` (optional) receives one line per unsupported segment.
CapsuleFit fit_capsules(const rig::Skeleton& skeleton, const rig::SkinMesh& skin, const std::vector<double>& vertex_weight,
                        double min_length, std::vector<std::string>* notes);

// fit_capsules with every vertex weighted by its one-ring area (vertex_ring_areas), so that densely
// tessellated regions (faces, hands) do not outvote sparse ones. The fit the glTF reader uses.
// `refused_faces` (optional): how many triangles of a non-manifold skin did not weigh in (see
// vertex_ring_areas).
CapsuleFit fit_capsules_area_weighted(const rig::Skeleton& skeleton, const rig::SkinMesh& skin, double min_length,
                                      std::vector<std::string>* notes, int* refused_faces = nullptr);

// Radii only (CapsuleFit::radius) with every vertex counted once, or weighted, without tips and
// with no minimum length: what the segment fit alone gives.
std::vector<double> fit_capsule_radii(const rig::Skeleton& skeleton, const rig::SkinMesh& skin,
                                      std::vector<std::string>* notes);
std::vector<double> fit_capsule_radii_weighted(const rig::Skeleton& skeleton, const rig::SkinMesh& skin,
                                               const std::vector<double>& vertex_weight,
                                               std::vector<std::string>* notes);

// Each vertex's one-ring area (a third of the area of every triangle around it) over the skin's
// triangles, taken in order; 0 for vertices on no triangle. Empty when the skin has no usable
// triangle. Triangles that would make the surface non-manifold (a third face on an edge, a face
// against its neighbour's orientation, a corner already closed all round) add no area;
// `refused_faces` (optional) receives how many there were, and nothing is printed about them.
// Degenerate triangles and triangles with an index out of range are skipped and not counted.
std::vector<double> vertex_ring_areas(const rig::SkinMesh& skin, int* refused_faces = nullptr);

// fit_capsule_radii weighted by one-ring areas; a skin without triangles is fitted unweighted.
// `refused_faces` as for vertex_ring_areas.
std::vector<double> fit_capsule_radii_area_weighted(const rig::Skeleton& skeleton, const rig::SkinMesh& skin,
                                                    std::vector<std::string>* notes, int* refused_faces = nullptr);

}  // namespace untangle::mesh

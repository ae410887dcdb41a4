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

}  // namespace untangle::mesh

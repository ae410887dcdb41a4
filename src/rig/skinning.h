#pragma once
// Linear-blend skinning on the CPU (exports and tests; the editor skins on the GPU the same way):
// a vertex follows each influencing joint j by world_j(q) * world_j(rest)^-1, the rest pose being
// the bind pose the skin was captured in.
#include <vector>

#include "core/types.h"
#include "rig/skeleton.h"
#include "rig/skin.h"

namespace untangle::rig {

// q  #coordinates pose. Returns #vertices world positions.
std::vector<Vec3> skin_vertices(const Skeleton& skeleton, const SkinMesh& skin, const VecX& q);

}  // namespace untangle::rig

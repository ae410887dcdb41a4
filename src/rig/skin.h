#pragma once
// A skinned surface as the rig sees it: bind-pose vertices with up to four joint influences.
// Used to fit capsules when a file gives no radii, and (later) to skin the mesh for drawing.
#include <array>
#include <vector>

#include "core/types.h"

namespace untangle::rig {

struct SkinMesh {
  std::vector<Vec3> positions;               // #vertices, world space, bind pose
  std::vector<std::array<int, 4>> joints;    // #vertices skeleton joint indices
  std::vector<Vec4> weights;                 // #vertices, summing to 1
  std::vector<std::array<int, 3>> triangles; // #triangles vertex indices
  bool empty() const { return positions.empty(); }
};

}  // namespace untangle::rig

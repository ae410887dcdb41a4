#pragma once
// The default character's skeleton: 22 joints laid out like ../shared/bench/rig.glb (T-pose, y up,
// metres, facing +z, left = +x), limbs of three or four links, human ranges of motion in the
// convention of extras.limits_deg (rest · Rz · Ry · Rx) and capsule radii per segment.
#include <vector>

#include "rig/skeleton.h"

namespace untangle::mesh {

// Joints in depth-first order (Hips first); every rest rotation is identity.
std::vector<rig::Joint> humanoid_joints();

}  // namespace untangle::mesh

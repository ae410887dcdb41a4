#pragma once
// The default character's skeleton: 22 joints laid out like ../shared/bench/rig.glb (T-pose, y up,
// metres, facing +z, left = +x), limbs of three or four links, human ranges of motion in the
// convention of extras.limits_deg (rest · Rz · Ry · Rx) and capsule radii per segment.
#include <vector>

#include "rig/skeleton.h"

namespace untangle::mesh {

// Joints in depth-first order (Hips first); every rest rotation is identity.
std::vector<rig::Joint> humanoid_joints();

// The same body in the layout and names of a Mixamo character with fingers, 65 joints: a spine of
// three growing links, shoulders, five four-joint fingers per hand (the fourth an end bone), toes
// with an end bone, and HeadTop_End. Radii per segment; no limits (like a real Mixamo file: the
// loader gives them human ranges by name, rig/human_limits.h). Depth-first, identity rest rotations.
std::vector<rig::Joint> humanoid_joints_with_fingers();

}  // namespace untangle::mesh

#pragma once
// The joint coordinates of a key's local rotations (what verify checks and repair edits): each
// joint's rotation read back by rig::coordinates_from_local_rotation.
#include <vector>

#include "core/types.h"
#include "rig/skeleton.h"

namespace untangle::solver {

// local  #joints local rotations. Returns #coordinates q.
VecX pose_from_rotations(const rig::Skeleton& skeleton, const std::vector<Quat>& local);

}  // namespace untangle::solver

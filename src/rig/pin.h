#pragma once
// A pin: keep a joint's world origin at a target. The user's pins belong to the pose being edited
// (the editor's undo history keeps them), and the solver holds them as constraint rows.
#include "core/types.h"

namespace untangle::rig {

struct Pin {
  int joint = -1;
  Vec3 target = Vec3::Zero();
};

}  // namespace untangle::rig

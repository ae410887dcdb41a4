#pragma once
// Private to the editor (editor.cc, editor_files.cc): one open character and what is derived from
// it. Heap-allocated and never moved, because the pose tools keep references into it.
#include <memory>

#include "io/character.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"
#include "runtime/pose_tools.h"
#include "ui/editor.h"

namespace untangle::ui {

struct Editor::Document {
  io::Character character;
  rig::Body body;
  rig::JointFrames bind_frames;  // forward kinematics at q = 0: the bind pose of the skin
  std::unique_ptr<runtime::PoseTools> tools;  // drag IK, turns, energy readings
};

}  // namespace untangle::ui

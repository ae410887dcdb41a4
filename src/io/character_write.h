#pragma once
// Writing a generated character (mesh::CharacterModel) as a new glTF file: one skin over the
// joints, one skinned mesh, inverse bind matrices, joint extras, one material. The style options
// make the same character look as other tools write it (Mixamo's prefixed names under a 0.01
// armature, Blender's Z-up turn and bone-aligned rest frames), which is how the tests get such
// characters without shipping any.
#include <string>

#include "core/status.h"
#include "core/types.h"
#include "mesh/character_model.h"

namespace untangle::io {

struct WriteStyle {
  std::string prefix;            // before every joint name, e.g. "mixamorig:"
  bool bone_aligned = false;     // rest frames whose local +Y runs along the bone to its first child
  bool radius_extras = true;     // extras.radius on every non-root joint
  bool limit_extras = true;      // extras.limits_deg (only meaningful with identity rest frames)
  // A non-joint node above the root joint. The world stays the same: the skeleton's node values
  // are expressed inside it (translations divided by the scale, turned by the inverse rotation).
  bool armature = false;
  std::string armature_name = "Armature";
  double armature_scale = 1.0;
  Quat armature_rotation = Quat::Identity();
  std::string generator = "untangle make-character";
};

// Writes `model` (rest pose) to a .glb or .gltf, atomically. Refuses models that are not
// writable (no joints, weights that do not sum to 1, indices out of range), naming the problem.
Status save_character_model(const mesh::CharacterModel& model, const std::string& path, const WriteStyle& style = {});

}  // namespace untangle::io

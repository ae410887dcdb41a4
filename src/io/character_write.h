#pragma once
// Writing a generated character (mesh::CharacterModel) as a new glTF file: one skin over the
// joints, one skinned mesh, inverse bind matrices, joint extras, one material. The style options
// make the same character look as other tools write it (Mixamo's prefixed names under a 0.01
// armature, Blender's Z-up turn and bone-aligned rest frames), which is how the tests get such
// characters without shipping any.
#include <string>

#include "core/status.h"
#include "core/types.h"
#include "io/atomic_file.h"
#include "mesh/character_model.h"

namespace untangle::io {

// A joint that moves no skin, as rigs carry them: an IK target or pole under the armature, a
// socket under a hand. It is listed in the skin (with an inverse bind matrix) but no vertex is
// weighted to it.
struct HelperJoint {
  std::string name;
  std::string parent;             // a model joint's name, or "" for the top (under the armature)
  Vec3 position = Vec3::Zero();   // world position at rest, metres
};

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
  // The shapes other exporters give the same character, for tests (README.md, "What it reads"):
  // a transform on the skinned mesh node, which glTF's skinning rule ignores (Blender writes one);
  Quat mesh_node_rotation = Quat::Identity();
  double mesh_node_scale = 1.0;
  Vec3 mesh_node_translation = Vec3::Zero();
  bool unnamed_joints = false;     // joint nodes without names
  int skin_count = 1;              // the mesh split over this many mesh nodes, each with its own skin
  double bind_shape_scale = 1.0;   // positions stored in 1/scale units, inverse binds carrying the scale (COLLADA2GLTF)
  std::string control_root;        // an unweighted joint between the armature and the root ("Root")
  std::vector<HelperJoint> helpers;
};

// Writes `model` (rest pose) to a .glb or .gltf, atomically. Refuses models that are not
// writable (no joints, weights that do not sum to 1, indices out of range), naming the problem.
Status save_character_model(const mesh::CharacterModel& model, const std::string& path, const WriteStyle& style = {},
                            Durability durability = Durability::kFlushed);

}  // namespace untangle::io

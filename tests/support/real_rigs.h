#pragma once
// Characters shaped like the ones users bring, made with the project's own generator and writer
// (no third-party files): Mixamo's spine of growing links, shoulders and skinned fingers, a cartoon
// head, rigs without end bones; and the file layouts of real exporters (Blender's Mixamo export,
// COLLADA2GLTF, Ready Player Me, rigs with IK and control bones, unnamed joints).
#include <string>
#include <vector>

#include "io/character_write.h"
#include "rig/skeleton.h"
#include "mesh/character_model.h"

namespace untangle::testing {

struct RealRigShape {
  bool fingers = false;       // five three-link fingers per hand, skinned, instead of one hand bone
  bool mixamo_spine = true;   // Spine, Spine1, Spine2 of growing lengths and two shoulders
  bool cartoon_head = false;  // a head twice as wide as a human's on the same bone
  bool end_bones = true;      // HeadTop_End-like leaves (some exporters drop them)
};

// A humanoid (T-pose, y up, metres, facing +z, left = +x) with Mixamo's joint names, its VTK
// surface and OpenMesh skin weights. Rest rotations identity; no limits.
mesh::CharacterModel real_rig_model(const RealRigShape& shape);
// The 65-joint Mixamo-shaped rig with skinned fingers: the shape most tests write in each layout.
mesh::CharacterModel fingered_rig_model();

struct ExporterStyle {
  std::string name;
  io::WriteStyle style;
};

// Blender's Mixamo export: "mixamorig:" names, bone-aligned frames, an armature scaled 0.01 and
// turned 90° about x, the skinned mesh node under it with a transform of its own; no extras.
io::WriteStyle blender_mixamo_style();
// COLLADA2GLTF: identity frames, the bind shape's scale carried by the inverse bind matrices.
io::WriteStyle collada2gltf_style();
// Ready Player Me: the body split over four skinned meshes, one skin each.
io::WriteStyle ready_player_me_style();
// A rig with a control root, IK targets and poles under the armature and a socket on a hand.
io::WriteStyle ik_rig_style();
// three.js-style: joints without names.
io::WriteStyle unnamed_joints_style();

std::vector<ExporterStyle> exporter_styles();

// A pose of `skeleton` in which each named joint's bone is turned in world space by its rotation
// from where the rest pose has it (joints matched by name with any prefix; the others keep their
// local rotations from `q`). What an animator means by "swing the arm forward 40 degrees".
VecX turn_bones(const rig::Skeleton& skeleton, const VecX& q, const std::vector<std::pair<std::string, Quat>>& turns);

// The left arm forward, the forearm folded back so that the hand sits inside the chest: the wrist
// 5 cm inside the chest's surface, the hand's capsule beyond it about 12 cm deep. Joints of
// `model` written in `style` (names as loaded_name gives them).
VecX hand_in_chest(const rig::Skeleton& skeleton, const VecX& q, const mesh::CharacterModel& model,
                   const io::WriteStyle& style);

// The legal pose nearest to q: each joint with limits gets the coordinates inside its box (locked
// axes at their value) whose rotation is nearest to q's, trying both Euler solutions.
VecX within_limits(const rig::Skeleton& skeleton, const VecX& q);

// The node index of the model's root joint (Hips) in a file of `style`.
int root_node_index(const io::WriteStyle& style);

// The name the loader gives a model joint in a file of `style` ("node<N>" when joints are unnamed).
std::string loaded_name(const mesh::CharacterModel& model, const io::WriteStyle& style, const std::string& joint);

// Writes `model` in `style` to dir/name.glb and returns the path (aborts the test on failure).
std::string write_rig(const mesh::CharacterModel& model, const io::WriteStyle& style, const std::string& dir,
                      const std::string& name);

}  // namespace untangle::testing

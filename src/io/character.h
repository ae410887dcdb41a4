#pragma once
// glTF in and out. A character file becomes a format-neutral Character (skeleton, pose, skin,
// animations); writing puts a pose or a motion back into a copy of the file it came from, so
// mesh, skin, materials and node extras survive.
#include <memory>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/types.h"
#include "rig/motion.h"
#include "rig/skeleton.h"
#include "rig/skin.h"

namespace untangle::io {

// The loaded glTF document, kept opaque so that no header outside io sees tinygltf.
class Document;

struct NamedAnimation {
  std::string name;
  rig::KeyedMotion keys;
};

struct Character {
  std::string path;                    // the file it came from, for messages
  rig::Skeleton skeleton;              // radii filled (from extras or fitted from the skin)
  VecX pose;                           // q of the file's node rotations (skeleton.h)
  rig::SkinMesh skin;                  // every skinned primitive of the character's skins, rest pose (q = 0), world
  std::vector<NamedAnimation> animations;
  std::vector<std::string> notes;      // what the loader folded, fitted, merged or skipped
  std::vector<int> joint_nodes;        // glTF node index of each skeleton joint
  std::vector<bool> radius_fitted;     // per joint: radius fitted from the skin (not from extras)
  std::vector<bool> tip_fitted;        // per joint: tip capsule fitted from the skin
  std::vector<double> node_scale;      // per joint: metres per unit of the joint node's own frame at rest
  std::shared_ptr<const Document> document;
};

// Reads a .glb or .gltf (embedded or external buffers). Errors name the file and the problem.
StatusOr<Character> load_character(const std::string& path);

// The pose of `source` expressed on `target`'s skeleton (joints matched by name). Fails, naming
// both files, when the two skeletons differ (joint names or parents).
StatusOr<VecX> match_pose(const Character& target, const Character& source);

// Writes the character in pose q, without animations. Atomic: nothing is written on failure and an
// existing file is replaced by rename.
Status save_pose(const Character& character, const VecX& q, const std::string& path);

// Writes the character (posed at the motion's first frame) plus one LINEAR animation called
// `animation_name` with a rotation channel per joint (and a translation channel for the root if
// it moves), one key per frame at motion.fps. Atomic like save_pose.
Status save_motion(const Character& character, const rig::Motion& motion,
                   const std::string& animation_name, const std::string& path);

}  // namespace untangle::io

#pragma once
// PRIVATE to the io module. The pieces of load_character, one file each: the skeleton
// (character_read.cc), the skin mesh (skin_read.cc) and the animations (animation_read.cc).
#include <string>
#include <vector>

#include "core/status.h"
#include "core/types.h"
#include "io/character.h"
#include "io/document.h"

namespace untangle::io {

// How the skeleton maps onto the document, for the readers that come after it.
struct SkeletonMap {
  int skin = -1;                  // the skin the skeleton comes from
  std::vector<int> joint_nodes;   // skeleton joint -> node
  std::vector<int> skin_to_joint; // index in skin.joints -> skeleton joint
  std::vector<int> node_to_joint; // node -> skeleton joint, -1 for other nodes
  std::vector<Quat> node_rotation;  // skeleton joint -> its node's local rotation (the file's pose)
};

// Every primitive of every mesh node that uses the skin, in bind pose world space.
StatusOr<rig::SkinMesh> read_skin_mesh(const Document& doc, const SkeletonMap& map, const std::vector<Mat4>& world,
                                       std::vector<std::string>* notes);

// The document's animations as keyed local rotations of the skeleton's joints.
StatusOr<std::vector<NamedAnimation>> read_animations(const Document& doc, const SkeletonMap& map,
                                                      std::vector<std::string>* notes);

}  // namespace untangle::io

#pragma once
// PRIVATE to the io module. The pieces of load_character, one file each: the skeleton
// (character_read.cc), the skin mesh (skin_read.cc) and the animations (animation_read.cc).
#include <array>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/types.h"
#include "io/character.h"
#include "io/document.h"

namespace untangle::io {

// The skinned triangles of every mesh node that uses one of the character's skins, as stored:
// positions in the mesh's own space (the glTF rule places a skinned vertex by its joints alone,
// never by the mesh node's transform), influences on glTF node indices.
struct RawSkin {
  std::vector<Vec3> positions;               // #vertices, POSITION as stored
  std::vector<int> skin;                     // #vertices, the glTF skin the vertex belongs to
  std::vector<std::array<int, 4>> nodes;     // #vertices, joint nodes of the four strongest influences (-1: none)
  std::vector<Vec4> weights;                 // #vertices, normalised to sum 1 (all 0: unweighted)
  std::vector<std::array<int, 3>> triangles; // #triangles
};

// Whether the node's extras, as the file writes them, have the member `key` (null, [] and {}
// included, which tinygltf's Value drops; extras_json.cc).
bool extras_written_with(const tinygltf::Node& node, const char* key);
// Whether that member, as written, is `rows` arrays of `columns` numbers each.
bool extras_number_table(const tinygltf::Node& node, const char* key, size_t rows, size_t columns);

// Refuses a character whose skins list more distinct joints than Untangle takes (kMaxJoints in
// skin_read.cc), before any work that grows with the joints.
Status check_joint_count(const tinygltf::Model& m, const std::vector<int>& skins, const std::string& path);

// Reads every triangle primitive of every mesh node whose skin is in `skins`.
StatusOr<RawSkin> read_raw_skin(const Document& doc, const std::vector<int>& skins, std::vector<std::string>* notes);

// How the skeleton maps onto the document, for the readers that come after it.
struct SkeletonMap {
  std::vector<int> joint_nodes;   // skeleton joint -> node
  std::vector<int> node_to_joint; // node -> skeleton joint, -1 for other nodes
  std::vector<Quat> node_rotation;  // skeleton joint -> its node's local rotation (the file's pose)
};

// The document's animations as keyed local rotations of the skeleton's joints.
StatusOr<std::vector<NamedAnimation>> read_animations(const Document& doc, const SkeletonMap& map,
                                                      std::vector<std::string>* notes);

}  // namespace untangle::io

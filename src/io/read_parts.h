#pragma once
// PRIVATE to the io module. The pieces of load_character (character_read.cc), one file each: the
// skins and the skeleton (skeleton_read.cc), the skin mesh (skin_read.cc) and the animations
// (animation_read.cc).
#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/types.h"
#include "io/character.h"
#include "io/document.h"

namespace untangle::io {

// Below this a vertex weight is rounding, not skinning.
constexpr double kWeightEpsilon = 1e-4;

// The skinned triangles of every mesh node that uses one of the character's skins, as stored:
// positions in the mesh's own space (the glTF rule places a skinned vertex by its joints alone,
// never by the mesh node's transform), influences on glTF node indices. Without its geometry (a
// capsules-only load that fits no capsule) only the counts and `weighted` are filled: the checks
// are the same either way.
struct RawSkin {
  bool has_geometry = false;                 // the per-vertex and triangle arrays are filled
  size_t vertex_count = 0;
  std::vector<bool> weighted;                // #nodes: some vertex weighs the node above kWeightEpsilon
  std::vector<Vec3> positions;               // #vertices, POSITION as stored
  std::vector<int> skin;                     // #vertices, the glTF skin the vertex belongs to
  std::vector<std::array<int, 4>> nodes;     // #vertices, joint nodes of the four strongest influences (-1: none)
  std::vector<Vec4> weights;                 // #vertices, normalised to sum 1 (all 0: unweighted)
  std::vector<std::array<int, 3>> triangles; // #triangles
};

// Whether tinygltf's Value lost part of the member `key` of the node's extras as the file writes
// them: a null, [] or {} anywhere in it, which the Value drops (extras_json.cc). The Value holds
// the rest of the member as written.
bool extras_dropped_in(const tinygltf::Node& node, const char* key);

// Refuses a character whose skins list more than `max_joints` distinct joints (LoadLimits), before
// any work that grows with the joints.
Status check_joint_count(const tinygltf::Model& m, const std::vector<int>& skins, int max_joints,
                         const std::string& path);

// Reads every triangle primitive of every mesh node whose skin is in `skins`; its geometry only
// when asked (messages and notes are the same either way).
StatusOr<RawSkin> read_raw_skin(const Document& doc, const std::vector<int>& skins, bool geometry,
                                std::vector<std::string>* notes);

// How the skeleton maps onto the document, for the readers that come after it.
struct SkeletonMap {
  std::vector<int> joint_nodes;   // skeleton joint -> node
  std::vector<int> node_to_joint; // node -> skeleton joint, -1 for other nodes
  std::vector<Quat> node_rotation;  // skeleton joint -> its node's local rotation (the file's pose)
};

// The skins of one character (README.md, "One body per character") and their inverse bind
// matrices by node (empty for a skin without them: the spec's identity).
struct CharacterSkins {
  std::vector<int> skins;
  std::map<int, std::map<int, Mat4>> inverse_bind;  // skin -> node -> inverse bind matrix
};
// More than `max_joints` distinct joints is refused before any per-joint work (check_joint_count).
StatusOr<CharacterSkins> read_character_skins(const tinygltf::Model& m, int max_joints, const std::string& path,
                                             std::vector<std::string>* notes);

// Which joint nodes form the skeleton, in topological order (see skeleton_read.cc): the root is
// the lowest joint above every joint that moves skin (`weighted`, per node); helpers are left out.
StatusOr<std::vector<int>> skeleton_nodes(const tinygltf::Model& m, const std::vector<int>& skins,
                                          const std::vector<int>& parents, const std::vector<bool>& weighted,
                                          const std::string& path, std::vector<std::string>* notes);

// What a joint node's extras say beyond its limits and radius (which go into the joint).
struct JointExtras {
  bool has_radius = false;
  bool has_tip = false;
  Vec3 tip_in_node = Vec3::Zero();  // the node's own units
};

// The skeleton in its bind pose (from the inverse bind matrices, never the file's node values),
// placed where the file puts its root.
struct BindSkeleton {
  std::vector<rig::Joint> joints;   // bind offsets and rest rotations, the file's extras applied
  Eigen::Isometry3d root_frame = Eigen::Isometry3d::Identity();
  SkeletonMap map;
  std::map<int, Mat4> bind;         // node -> bind matrix (inverse of its inverse bind), bind space
  Mat4 placement = Mat4::Identity();  // bind space -> the rest pose's world
  std::vector<double> node_scale;   // per joint: metres per unit of its node's frame
  std::vector<JointExtras> extras;  // per joint
};
StatusOr<BindSkeleton> read_bind_skeleton(const tinygltf::Model& m, const CharacterSkins& skins,
                                          const std::vector<int>& parents, const std::vector<Mat4>& world,
                                          const std::vector<bool>& weighted, const std::vector<int>& joint_nodes,
                                          const std::string& path, std::vector<std::string>* notes);

// The raw skin placed in the rest pose by glTF's rule (vertex = sum of weight * joint world *
// inverse bind * position, every joint at its bind), influences on skeleton joints.
rig::SkinMesh place_skin(const RawSkin& raw, const CharacterSkins& skins, const BindSkeleton& skeleton,
                         const std::vector<int>& parents, const std::vector<Mat4>& world);

inline std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The document's animations as keyed local rotations of the skeleton's joints. More than
// `max_keys` key times over all animations is refused before they are resampled (LoadLimits).
StatusOr<std::vector<NamedAnimation>> read_animations(const Document& doc, const SkeletonMap& map, int max_keys,
                                                      std::vector<std::string>* notes);

}  // namespace untangle::io

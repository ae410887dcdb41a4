#pragma once
// PRIVATE to the io module: include only from src/io/*.cc. The parsed glTF document behind a
// Character, kept so that writing copies everything Untangle does not understand (materials,
// textures, cameras, extensions) untouched.
#include <memory>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "core/status.h"

namespace untangle::io {

class Document {
 public:
  tinygltf::Model model;
  std::string path;                // the file it was read from
  std::vector<std::string> notes;  // tinygltf's warnings, rephrased
};

// Reads and parses a .glb or .gltf (format told by its first bytes, not its name). Images are not
// decoded: their bytes stay where they were (bufferView, external uri) or, for data URIs, in
// Image::image with as_is set, so that writing can put them back.
// A skin listing more than `max_joints` joints is refused before the parse (LoadLimits::max_joints).
StatusOr<std::shared_ptr<Document>> read_document(const std::string& path, int max_joints);

// "PATH: its skin has N joints, more than the M Untangle takes (the joint limit; --max-joints N raises it)"
inline Status too_many_joints(const std::string& path, size_t joints, int max_joints) {
  return invalid_input(path + ": its skin has " + std::to_string(joints) + " joints, more than the " +
                       std::to_string(max_joints) + " Untangle takes (the joint limit; --max-joints N raises it)");
}

// "PATH: what" as an invalid-input status: every message names the file.
inline Status file_error(const std::string& path, const std::string& what) {
  return invalid_input(path + ": " + what);
}

// "node 3 'Spine'" (or "node 3" when unnamed), for messages.
inline std::string node_label(const tinygltf::Model& model, int node) {
  std::string label = "node " + std::to_string(node);
  if (node >= 0 && node < static_cast<int>(model.nodes.size()) && !model.nodes[node].name.empty())
    label += " '" + model.nodes[node].name + "'";
  return label;
}

// "mesh 0 'Body'" (or "mesh 0" when unnamed), for messages; `mesh` must exist.
inline std::string mesh_label(const tinygltf::Model& model, size_t mesh) {
  const std::string& name = model.meshes[mesh].name;
  return "mesh " + std::to_string(mesh) + (name.empty() ? "" : " '" + name + "'");
}

// "skin 0 'Armature'" (or "skin 0" when unnamed), for messages; `skin` must exist.
inline std::string skin_label(const tinygltf::Model& model, size_t skin) {
  const std::string& name = model.skins[skin].name;
  return "skin " + std::to_string(skin) + (name.empty() ? "" : " '" + name + "'");
}

// The morph targets of a mesh: its first primitive's (all of a mesh's primitives have as many).
inline size_t morph_target_count(const tinygltf::Mesh& mesh) {
  return mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size();
}

}  // namespace untangle::io

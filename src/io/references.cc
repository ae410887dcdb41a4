#include "io/references.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "io/document.h"

namespace untangle::io {

namespace {

// glTF's primitive modes: POINTS (0) to TRIANGLE_FAN (6).
constexpr int kLastPrimitiveMode = 6;

// "PATH: WHO uses KIND N, which does not exist (the file has M KINDs)" unless N is -1 (unset) or
// one of the `count` objects.
Status check_index(int index, size_t count, const std::string& who, const char* kind, const std::string& path) {
  if (index == -1 || (index >= 0 && static_cast<size_t>(index) < count)) return Status::ok();
  return file_error(path, who + " uses " + kind + " " + std::to_string(index) +
                              ", which does not exist (the file has " + std::to_string(count) + " " + kind +
                              (count == 1 ? "" : "s") + ")");
}

// A mesh's or a node's default morph weights: none, or one per morph target.
Status check_weights(size_t weights, const tinygltf::Mesh& mesh, const std::string& who, const std::string& path) {
  const size_t targets = morph_target_count(mesh);
  if (weights == 0 || weights == targets) return Status::ok();
  return file_error(path, who + " has " + std::to_string(weights) + " morph weights for " + std::to_string(targets) +
                              (targets == 1 ? " morph target" : " morph targets"));
}

Status check_scenes(const tinygltf::Model& m, const std::string& path) {
  if (m.defaultScene >= 0)
    if (Status s = check_index(m.defaultScene, m.scenes.size(), "the document", "scene", path); !s.is_ok()) return s;
  for (size_t i = 0; i < m.scenes.size(); ++i)
    for (const int node : m.scenes[i].nodes)
      if (Status s = check_index(node, m.nodes.size(), "scene " + std::to_string(i), "node", path); !s.is_ok())
        return s;
  return Status::ok();
}

Status check_nodes(const tinygltf::Model& m, const std::string& path) {
  for (int n = 0; n < static_cast<int>(m.nodes.size()); ++n) {
    const tinygltf::Node& node = m.nodes[n];
    const std::string who = node_label(m, n);
    for (const Status& s : {check_index(node.mesh, m.meshes.size(), who, "mesh", path),
                            check_index(node.skin, m.skins.size(), who, "skin", path),
                            check_index(node.camera, m.cameras.size(), who, "camera", path)})
      if (!s.is_ok()) return s;
    if (!node.weights.empty()) {
      if (node.mesh < 0) return file_error(path, who + " has morph weights but no mesh");
      if (Status s = check_weights(node.weights.size(), m.meshes[node.mesh], who, path); !s.is_ok()) return s;
    }
  }
  // Every later step indexes nodes by a skin's joints, with or without inverse bind matrices.
  for (size_t i = 0; i < m.skins.size(); ++i) {
    if (Status s = check_index(m.skins[i].skeleton, m.nodes.size(),
                               "skin " + std::to_string(i) + " (its skeleton root)", "node", path);
        !s.is_ok())
      return s;
    for (const int n : m.skins[i].joints)
      if (n < 0 || n >= static_cast<int>(m.nodes.size()))
        return file_error(path, skin_label(m, i) + " lists joint node " + std::to_string(n) + ", which does not exist");
  }
  return Status::ok();
}

Status check_meshes(const tinygltf::Model& m, const std::string& path) {
  for (size_t i = 0; i < m.meshes.size(); ++i) {
    if (Status s = check_weights(m.meshes[i].weights.size(), m.meshes[i], mesh_label(m, i), path); !s.is_ok()) return s;
    for (size_t p = 0; p < m.meshes[i].primitives.size(); ++p) {
      const tinygltf::Primitive& prim = m.meshes[i].primitives[p];
      const std::string who = mesh_label(m, i) + " primitive " + std::to_string(p);
      if (Status s = check_index(prim.material, m.materials.size(), who, "material", path); !s.is_ok()) return s;
      if (prim.mode < -1 || prim.mode > kLastPrimitiveMode)
        return file_error(path, who + " has mode " + std::to_string(prim.mode) + ", which glTF does not define (0 to " +
                                    std::to_string(kLastPrimitiveMode) + ")");
      if (prim.targets.size() != morph_target_count(m.meshes[i]))
        return file_error(
            path, who + " has " + std::to_string(prim.targets.size()) + " morph targets where primitive 0 has " +
                      std::to_string(morph_target_count(m.meshes[i])) + ": a mesh's primitives have the same ones");
    }
  }
  return Status::ok();
}

Status check_materials(const tinygltf::Model& m, const std::string& path) {
  for (size_t i = 0; i < m.materials.size(); ++i) {
    const tinygltf::Material& material = m.materials[i];
    const std::string who = "material " + std::to_string(i) + (material.name.empty() ? "" : " '" + material.name + "'");
    const std::vector<std::pair<const char*, int>> textures = {
        {" (base colour)", material.pbrMetallicRoughness.baseColorTexture.index},
        {" (metallic-roughness)", material.pbrMetallicRoughness.metallicRoughnessTexture.index},
        {" (normal map)", material.normalTexture.index},
        {" (occlusion)", material.occlusionTexture.index},
        {" (emissive)", material.emissiveTexture.index}};
    for (const auto& [use, index] : textures)
      if (Status s = check_index(index, m.textures.size(), who + use, "texture", path); !s.is_ok()) return s;
  }
  for (size_t i = 0; i < m.textures.size(); ++i) {
    const std::string who = "texture " + std::to_string(i);
    for (const Status& s : {check_index(m.textures[i].source, m.images.size(), who, "image", path),
                            check_index(m.textures[i].sampler, m.samplers.size(), who, "sampler", path)})
      if (!s.is_ok()) return s;
  }
  return Status::ok();
}

// An extension a file requires changes what its data means; a reader that does not know it must
// refuse the file (glTF 2.0, 3.12). Untangle carries materials, textures and lights over untouched,
// so extensions of those alone may be required; any other (compressed or quantized geometry,
// compressed buffers, one Untangle has never heard of) would have it read the skin or the keys
// wrong, or write a file that claims what it no longer holds.
bool carried_untouched(const std::string& extension) {
  for (const char* prefix : {"KHR_materials_", "KHR_texture_", "EXT_texture_", "KHR_lights_punctual"})
    if (extension.rfind(prefix, 0) == 0) return true;
  return false;
}

Status check_required_extensions(const tinygltf::Model& m, const std::string& path) {
  for (const std::string& extension : m.extensionsRequired) {
    if (std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), extension) == m.extensionsUsed.end())
      return file_error(path, "requires the extension " + extension + " without listing it in extensionsUsed");
    if (!carried_untouched(extension))
      return file_error(path, "requires the glTF extension " + extension +
                                  ", which Untangle does not read (export the file without it)");
  }
  return Status::ok();
}

}  // namespace

Status check_declarations(const tinygltf::Model& model, const std::string& path) {
  // A glTF 2 file says so in asset.version ("2.0"); another major version is a format this reader
  // does not know, and writing it back would keep the claim.
  if (model.asset.version.rfind("2.", 0) != 0)
    return file_error(path, "asset.version is \"" + model.asset.version + "\": Untangle reads glTF 2.0");
  return check_required_extensions(model, path);
}

namespace {

bool is_ancestor_or_self(const std::vector<int>& parents, int above, int node) {
  for (int n = node; n >= 0; n = parents[n])
    if (n == above) return true;
  return false;
}

int depth_of(const std::vector<int>& parents, int node) {
  int depth = 0;
  for (int n = node; parents[n] >= 0; n = parents[n]) ++depth;
  return depth;
}

// The deepest node above (or equal to) every joint; -1 when they hang under different roots (or
// there are none). Pairwise, so that a chain of a thousand joints costs a million steps, not a
// billion.
int closest_common_root(const std::vector<int>& parents, const std::vector<int>& joints) {
  if (joints.empty()) return -1;
  int root = joints.front(), root_depth = depth_of(parents, root);
  for (const int joint : joints) {
    int n = joint, depth = depth_of(parents, joint);
    for (; depth > root_depth; --depth) n = parents[n];
    for (; root_depth > depth; --root_depth) root = parents[root];
    while (n != root) {
      n = parents[n];
      root = parents[root];
      --root_depth;
    }
    if (root < 0) return -1;
  }
  return root;
}

}  // namespace

Status mend_skin_roots(tinygltf::Model& model, const std::vector<int>& parents, const std::string& path,
                       std::vector<std::string>& notes) {
  for (size_t i = 0; i < model.skins.size(); ++i) {
    tinygltf::Skin& skin = model.skins[i];
    const int root = closest_common_root(parents, skin.joints);
    if (root < 0 && !skin.joints.empty())
      return file_error(path, "the joints of " + skin_label(model, i) +
                                  " share no root node (glTF asks that a skin's joints hang under one)");
    if (skin.skeleton < 0) continue;
    const auto below = [&](int joint) { return is_ancestor_or_self(parents, skin.skeleton, joint); };
    const auto stray = std::find_if_not(skin.joints.begin(), skin.joints.end(), below);
    if (stray == skin.joints.end()) continue;
    notes.push_back(skin_label(model, i) + " named " + node_label(model, skin.skeleton) +
                    " as its skeleton root, which is not above its joint " + node_label(model, *stray) +
                    ": files written from it name " + node_label(model, root) + ", the joints' common root");
    skin.skeleton = root;
  }
  return Status::ok();
}

Status check_references(const tinygltf::Model& model, const std::string& path) {
  for (auto check : {check_scenes, check_nodes, check_meshes, check_materials})
    if (Status s = check(model, path); !s.is_ok()) return s;
  return Status::ok();
}

}  // namespace untangle::io

// check_accessor_uses: every accessor the document uses, checked against what its use needs (the
// glTF 2.0 spec's types per attribute, view, stride and bounds), whether Untangle reads it or only
// carries it over into what it writes: a NORMAL on a wrong view would otherwise be written on.
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "io/accessor.h"
#include "io/document.h"

namespace untangle::io {

namespace {

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// The spec's accessor types for a vertex attribute (glTF 2.0, 3.7.2.1); custom "_NAME"
// attributes may be anything.
AccessorSpec attribute_spec(const std::string& name) {
  AccessorSpec spec;
  if (name == "POSITION" || name == "NORMAL") {
    spec.types = {TINYGLTF_TYPE_VEC3};
    spec.component_types = {kFloat};
  } else if (name == "TANGENT") {
    spec.types = {TINYGLTF_TYPE_VEC4};
    spec.component_types = {kFloat};
  } else if (starts_with(name, "TEXCOORD_") || starts_with(name, "COLOR_") || starts_with(name, "WEIGHTS_")) {
    spec.types = starts_with(name, "TEXCOORD_") ? CodeList{TINYGLTF_TYPE_VEC2}
                 : starts_with(name, "COLOR_")  ? CodeList{TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}
                                                : CodeList{TINYGLTF_TYPE_VEC4};
    spec.component_types = {kFloat, kUnsignedByte, kUnsignedShort};
    spec.require_normalized_integers = true;
  } else if (starts_with(name, "JOINTS_")) {
    spec.types = {TINYGLTF_TYPE_VEC4};
    spec.component_types = {kUnsignedByte, kUnsignedShort};
  }
  return spec;
}

// The spec's sampler output types per channel path (glTF 2.0, 3.11).
AccessorSpec output_spec(const std::string& target_path) {
  if (target_path == "rotation")
    return {{TINYGLTF_TYPE_VEC4}, {kFloat, kByte, kUnsignedByte, kShort, kUnsignedShort}, true};
  if (target_path == "weights")
    return {{TINYGLTF_TYPE_SCALAR}, {kFloat, kByte, kUnsignedByte, kShort, kUnsignedShort}, true};
  return {{TINYGLTF_TYPE_VEC3}, {kFloat}, false};  // translation, scale
}

// The validator's tolerance for a unit normal (its ACCESSOR_VECTOR3_NON_UNIT error).
constexpr double kUnitLengthTolerance = 0.00465;

// Normals must be unit vectors: a NORMAL accessor over other data (a view of weights, of
// positions) passes every layout check and only shows here.
Status check_normals(const tinygltf::Model& m, int accessor, const std::string& what, const std::string& path) {
  auto normals = read_accessor(m, accessor, attribute_spec("NORMAL"), path, what);
  if (!normals.is_ok()) return normals.status();
  for (size_t i = 0; i < normals->count; ++i) {
    const double* n = normals->values.data() + 3 * i;
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (std::abs(length - 1.0) > kUnitLengthTolerance)
      return file_error(path, "accessor " + std::to_string(accessor) + " (" + what + ") holds a normal of length " +
                                  std::to_string(length) + " at element " + std::to_string(i) +
                                  ", where normals are unit vectors: does it point at the right buffer view?");
  }
  return Status::ok();
}

// `index_views`: the buffer views some primitive reads its indices from (tinygltf rewrites the
// views' targets from their use, so the file's own targets cannot tell).
Status check_primitive(const tinygltf::Model& m, const tinygltf::Primitive& prim, const std::set<int>& index_views,
                       const std::string& label, const std::string& path) {
  const auto position = prim.attributes.find("POSITION");
  // An accessor (checked to exist) with as many elements as POSITION has vertices.
  auto one_per_vertex = [&](int accessor, const std::string& what) {
    if (position == prim.attributes.end() || position->second < 0 ||
        position->second >= static_cast<int>(m.accessors.size()) ||
        m.accessors[accessor].count == m.accessors[position->second].count)
      return Status::ok();
    return file_error(path, "accessor " + std::to_string(accessor) + " (" + what + ") has " +
                                std::to_string(m.accessors[accessor].count) + " elements for " +
                                std::to_string(m.accessors[position->second].count) + " vertices");
  };
  for (const auto& [name, accessor] : prim.attributes) {
    auto layout = check_accessor(m, accessor, attribute_spec(name), path, name + " of " + label);
    if (!layout.is_ok()) return layout.status();
    if (const int view = m.accessors[accessor].bufferView; index_views.count(view) > 0)
      return file_error(path, "accessor " + std::to_string(accessor) + " (" + name + " of " + label + "): buffer view " +
                                  std::to_string(view) + " holds indices, not vertex data");
    if (name == "NORMAL")
      if (Status s = check_normals(m, accessor, name + " of " + label, path); !s.is_ok()) return s;
    if (Status s = one_per_vertex(accessor, name + " of " + label); !s.is_ok()) return s;
  }
  // Morph targets: displacements of the attributes (glTF 2.0, 3.7.2.2), POSITION, NORMAL and
  // TANGENT as VEC3 floats, one per vertex. Untangle does not read them but writes them back.
  for (size_t t = 0; t < prim.targets.size(); ++t)
    for (const auto& [name, accessor] : prim.targets[t]) {
      const std::string what = name + " of morph target " + std::to_string(t) + " of " + label;
      const bool displacement = name == "POSITION" || name == "NORMAL" || name == "TANGENT";
      AccessorSpec spec = displacement ? AccessorSpec{{TINYGLTF_TYPE_VEC3}, {kFloat}, false} : attribute_spec(name);
      spec.allow_sparse = true;
      if (auto layout = check_accessor(m, accessor, spec, path, what); !layout.is_ok()) return layout.status();
      if (Status s = one_per_vertex(accessor, what); !s.is_ok()) return s;
    }
  if (prim.indices >= 0) {
    const AccessorSpec index_spec{{TINYGLTF_TYPE_SCALAR}, {kUnsignedByte, kUnsignedShort, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                                  false};
    if (auto layout = check_accessor(m, prim.indices, index_spec, path, "indices of " + label); !layout.is_ok())
      return layout.status();
  }
  return Status::ok();
}

Status check_skins(const tinygltf::Model& m, const std::string& path) {
  const AccessorSpec ibm_spec{{TINYGLTF_TYPE_MAT4}, {kFloat}, false};
  for (size_t s = 0; s < m.skins.size(); ++s) {
    const tinygltf::Skin& skin = m.skins[s];
    if (skin.inverseBindMatrices < 0) continue;
    const std::string what = "inverse bind matrices of skin " + std::to_string(s);
    if (auto layout = check_accessor(m, skin.inverseBindMatrices, ibm_spec, path, what); !layout.is_ok())
      return layout.status();
    if (m.accessors[skin.inverseBindMatrices].count < skin.joints.size())
      return file_error(path, "accessor " + std::to_string(skin.inverseBindMatrices) + " (" + what + ") has " +
                                  std::to_string(m.accessors[skin.inverseBindMatrices].count) + " matrices for " +
                                  std::to_string(skin.joints.size()) + " joints");
  }
  return Status::ok();
}

Status check_animations(const tinygltf::Model& m, const std::string& path) {
  const AccessorSpec time_spec{{TINYGLTF_TYPE_SCALAR}, {kFloat}, false};
  for (size_t a = 0; a < m.animations.size(); ++a) {
    const tinygltf::Animation& anim = m.animations[a];
    for (size_t c = 0; c < anim.channels.size(); ++c) {
      const int sampler = anim.channels[c].sampler;
      if (sampler < 0 || sampler >= static_cast<int>(anim.samplers.size())) continue;  // read_animations names it
      const tinygltf::AnimationSampler& s = anim.samplers[sampler];
      const std::string label = "animation " + std::to_string(a) + " sampler " + std::to_string(sampler);
      const std::string& target = anim.channels[c].target_path;
      // A path glTF does not define (or an extension's) is carried over as it is, its values of any type.
      const bool known = target == "translation" || target == "rotation" || target == "scale" || target == "weights";
      if (auto in = check_accessor(m, s.input, time_spec, path, "key times of " + label); !in.is_ok()) return in.status();
      auto out = check_accessor(m, s.output, known ? output_spec(target) : AccessorSpec{}, path, "values of " + label);
      if (!out.is_ok()) return out.status();
      const size_t keys = m.accessors[s.input].count, values = m.accessors[s.output].count;
      size_t per_key = s.interpolation == "CUBICSPLINE" ? 3 : 1;
      std::string of_what = " keys";
      if (target == "weights") {
        // One value per morph target per key, of a node that has them.
        const int node = anim.channels[c].target_node;
        if (node < 0 || node >= static_cast<int>(m.nodes.size())) continue;  // read_animations names it
        const int mesh = m.nodes[node].mesh;
        const size_t morphs = mesh >= 0 && mesh < static_cast<int>(m.meshes.size()) ? morph_target_count(m.meshes[mesh]) : 0;
        if (morphs == 0)
          return file_error(path, "animation " + std::to_string(a) + " channel " + std::to_string(c) +
                                      " animates the morph weights of " + node_label(m, node) +
                                      ", which has no morph targets");
        per_key *= morphs;
        of_what = " keys of " + std::to_string(morphs) + " morph targets";
      }
      if (values != per_key * keys)
        return file_error(path, "accessor " + std::to_string(s.output) + " (values of " + label + ") has " +
                                    std::to_string(values) + " elements for " + std::to_string(keys) + of_what);
    }
  }
  return Status::ok();
}

}  // namespace

Status check_accessor_uses(const tinygltf::Model& m, const std::string& path) {
  std::set<int> index_views;
  for (const tinygltf::Mesh& mesh : m.meshes)
    for (const tinygltf::Primitive& prim : mesh.primitives)
      if (prim.indices >= 0 && prim.indices < static_cast<int>(m.accessors.size()) &&
          m.accessors[prim.indices].bufferView >= 0)
        index_views.insert(m.accessors[prim.indices].bufferView);
  for (size_t i = 0; i < m.meshes.size(); ++i) {
    const tinygltf::Mesh& mesh = m.meshes[i];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const std::string label = mesh_label(m, i) + " primitive " + std::to_string(p);
      if (Status s = check_primitive(m, mesh.primitives[p], index_views, label, path); !s.is_ok()) return s;
    }
  }
  if (Status s = check_skins(m, path); !s.is_ok()) return s;
  return check_animations(m, path);
}

}  // namespace untangle::io

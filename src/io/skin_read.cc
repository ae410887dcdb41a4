// The skin as stored: every triangle primitive of every mesh node that uses one of the character's
// skins, with influences on node indices (character_read.cc places it).
#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <utility>

#include "io/accessor.h"
#include "io/read_parts.h"

namespace untangle::io {

namespace {

constexpr AccessorSpec kPositionSpec{{TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false};
constexpr AccessorSpec kJointsSpec{{TINYGLTF_TYPE_VEC4},
                                   {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                                   false};
constexpr AccessorSpec kWeightsSpec{{TINYGLTF_TYPE_VEC4},
                                    {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                                    true};
constexpr AccessorSpec kIndexSpec{{TINYGLTF_TYPE_SCALAR},
                                  {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                                  false};

int attribute(const tinygltf::Primitive& p, const char* name) {
  const auto it = p.attributes.find(name);
  return it == p.attributes.end() ? -1 : it->second;
}

using Influence = std::pair<double, int>;  // weight, skin joint index

}  // namespace

Status check_joint_count(const tinygltf::Model& m, const std::vector<int>& skins, int max_joints,
                         const std::string& path) {
  std::set<int> joints;
  for (const int s : skins) joints.insert(m.skins[s].joints.begin(), m.skins[s].joints.end());
  if (joints.size() <= static_cast<size_t>(max_joints)) return Status::ok();
  return too_many_joints(path, joints.size(), max_joints);
}

StatusOr<RawSkin> read_raw_skin(const Document& doc, const std::vector<int>& skins, bool geometry,
                                std::vector<std::string>* notes) {
  const tinygltf::Model& m = doc.model;
  const std::string& path = doc.path;
  RawSkin out;
  out.has_geometry = geometry;
  out.weighted.assign(m.nodes.size(), false);
  int zero_weight_vertices = 0;
  bool merged_extra_influences = false;
  for (int n = 0; n < static_cast<int>(m.nodes.size()); ++n) {
    const tinygltf::Node& node = m.nodes[n];
    // node.mesh in range: check_references.
    if (node.mesh < 0 || std::find(skins.begin(), skins.end(), node.skin) == skins.end()) continue;
    const tinygltf::Mesh& mesh = m.meshes[node.mesh];
    const std::vector<int>& skin_joints = m.skins[node.skin].joints;
    for (int p = 0; p < static_cast<int>(mesh.primitives.size()); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const std::string label = mesh_label(m, node.mesh) + " primitive " + std::to_string(p);
      const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES) {
        if (notes) notes->push_back("skipped " + label + ": not triangles (mode " + std::to_string(mode) + ")");
        continue;
      }
      const int position_id = attribute(prim, "POSITION"), joints_id = attribute(prim, "JOINTS_0"),
                weights_id = attribute(prim, "WEIGHTS_0");
      if (position_id < 0 || joints_id < 0 || weights_id < 0) {
        if (notes) notes->push_back("skipped " + label + ": no POSITION, JOINTS_0 or WEIGHTS_0");
        continue;
      }
      auto positions = view_accessor(m, position_id, kPositionSpec, path, "POSITION of " + label);
      if (!positions.is_ok()) return positions.status();
      const size_t count = positions->count();
      std::vector<AccessorView> joint_sets, weight_sets;
      for (int set = 0;; ++set) {
        const std::string suffix = "_" + std::to_string(set);
        const int jid = attribute(prim, ("JOINTS" + suffix).c_str()), wid = attribute(prim, ("WEIGHTS" + suffix).c_str());
        if (jid < 0 || wid < 0) break;
        auto j = view_accessor(m, jid, kJointsSpec, path, "JOINTS" + suffix + " of " + label);
        if (!j.is_ok()) return j.status();
        auto w = view_accessor(m, wid, kWeightsSpec, path, "WEIGHTS" + suffix + " of " + label);
        if (!w.is_ok()) return w.status();
        if (j->count() != count || w->count() != count)
          return file_error(path, label + ": JOINTS" + suffix + "/WEIGHTS" + suffix + " count differs from POSITION's");
        joint_sets.push_back(*j);
        weight_sets.push_back(*w);
      }
      merged_extra_influences = merged_extra_influences || joint_sets.size() > 1;

      const int base = static_cast<int>(out.vertex_count);
      out.vertex_count += count;
      if (prim.indices >= 0) {
        auto idx = view_accessor(m, prim.indices, kIndexSpec, path, "indices of " + label);
        if (!idx.is_ok()) return idx.status();
        if (idx->count() % 3 != 0)
          return file_error(path, "accessor " + std::to_string(prim.indices) + " (indices of " + label + ") has " +
                                      std::to_string(idx->count()) + " indices, not a multiple of 3");
        if (geometry) out.triangles.reserve(out.triangles.size() + idx->count() / 3);
        for (size_t t = 0; t < idx->count(); t += 3) {
          std::array<int, 3> tri{};
          for (int k = 0; k < 3; ++k) {
            const double v = idx->value(t + k, 0);
            if (v >= static_cast<double>(count))
              return file_error(path, "accessor " + std::to_string(prim.indices) + " (indices of " + label +
                                          ") has index " + std::to_string(static_cast<long long>(v)) + " for " +
                                          std::to_string(count) + " vertices");
            tri[k] = base + static_cast<int>(v);
          }
          if (geometry) out.triangles.push_back(tri);
        }
      } else {
        if (count % 3 != 0) return file_error(path, label + ": unindexed triangles whose vertex count is not a multiple of 3");
        if (geometry)
          for (size_t t = 0; t < count; t += 3) out.triangles.push_back({base + int(t), base + int(t + 1), base + int(t + 2)});
      }

      const int joint_count = static_cast<int>(skin_joints.size());
      // Grown once per primitive: growing by doubling copies (and, in a fresh process, faults in)
      // every vertex array again and again.
      if (geometry) {
        out.positions.reserve(out.positions.size() + count);
        out.skin.reserve(out.skin.size() + count);
        out.nodes.reserve(out.nodes.size() + count);
        out.weights.reserve(out.weights.size() + count);
      }
      std::vector<Influence> influences;
      for (size_t v = 0; v < count; ++v) {
        influences.clear();
        for (size_t set = 0; set < joint_sets.size(); ++set) {
          for (int k = 0; k < 4; ++k) {
            const double w = weight_sets[set].value(v, k);
            const int s = static_cast<int>(joint_sets[set].value(v, k));
            if (s >= joint_count) {
              // Exporters pad unused influences with arbitrary indices; only a weighted one is wrong.
              if (w > 0.0)
                return file_error(path, label + ": vertex " + std::to_string(v) + " is weighted to skin joint " +
                                            std::to_string(s) + ", the skin has " + std::to_string(joint_count));
              continue;
            }
            if (w > 0.0) influences.emplace_back(w, s);
          }
        }
        // More than four influences: keep the four strongest (SkinMesh holds four). Strongest
        // first, equal weights in the file's order: an insertion sort, since std::stable_sort
        // asks the heap for a buffer at every vertex.
        for (size_t a = 1; a < influences.size(); ++a)
          for (size_t b = a; b > 0 && influences[b].first > influences[b - 1].first; --b)
            std::swap(influences[b], influences[b - 1]);
        std::array<int, 4> nodes{-1, -1, -1, -1};
        Vec4 weights = Vec4::Zero();
        for (int k = 0; k < 4 && k < static_cast<int>(influences.size()); ++k) {
          nodes[k] = skin_joints[influences[k].second];
          weights[k] = influences[k].first;
        }
        const double sum = weights.sum();
        if (sum > 0.0) {
          weights /= sum;
        } else {
          ++zero_weight_vertices;
        }
        for (int k = 0; k < 4; ++k)
          if (nodes[k] >= 0 && weights[k] > kWeightEpsilon) out.weighted[nodes[k]] = true;
        if (!geometry) continue;
        out.positions.emplace_back(positions->value(v, 0), positions->value(v, 1), positions->value(v, 2));
        out.skin.push_back(node.skin);
        out.nodes.push_back(nodes);
        out.weights.push_back(weights);
      }
    }
  }
  if (notes && merged_extra_influences)
    notes->push_back("vertices with more than 4 influences keep their 4 strongest");
  if (notes && zero_weight_vertices > 0)
    notes->push_back(std::to_string(zero_weight_vertices) + " skin vertices have no weight (kept with zero weights)");
  if (notes && out.vertex_count == 0) notes->push_back("no skinned triangle mesh uses the skin: radii cannot be fitted");
  return out;
}

rig::SkinMesh place_skin(const RawSkin& raw, const CharacterSkins& skins, const BindSkeleton& skeleton,
                         const std::vector<int>& parents, const std::vector<Mat4>& world) {
  // The skin in the rest pose, by the glTF rule (vertex = sum of weight * joint world * inverse
  // bind * position), with every joint at its bind: the mesh node's own transform plays no part.
  const std::map<int, std::map<int, Mat4>>& ibm = skins.inverse_bind;
  const std::map<int, Mat4>& bind = skeleton.bind;
  const Mat4& placement = skeleton.placement;
  const SkeletonMap& map = skeleton.map;
  std::map<std::pair<int, int>, Mat4> to_rest;  // (skin, node) -> position to rest-pose world
  auto vertex_map = [&](int skin, int node) -> const Mat4& {
    auto it = to_rest.find({skin, node});
    if (it != to_rest.end()) return it->second;
    const std::map<int, Mat4>& own_skin = ibm.at(skin);
    const auto own = own_skin.find(node);
    const Mat4 inverse_bind = own == own_skin.end() ? Mat4(Mat4::Identity()) : own->second;
    const auto b = bind.find(node);
    const Mat4 joint_bind = b == bind.end() ? world[node] : b->second;
    return to_rest[{skin, node}] = placement * joint_bind * inverse_bind;
  };
  // An influence on a joint outside the skeleton moves with its nearest ancestor inside it.
  auto skeleton_joint = [&](int node) {
    for (int a = node; a >= 0; a = parents[a])
      if (map.node_to_joint[a] >= 0) return map.node_to_joint[a];
    return -1;
  };
  rig::SkinMesh skin;
  skin.triangles = raw.triangles;
  skin.positions.reserve(raw.positions.size());
  skin.joints.reserve(raw.positions.size());
  skin.weights.reserve(raw.positions.size());
  for (size_t v = 0; v < raw.positions.size(); ++v) {
    Vec3 placed = Vec3::Zero();
    std::array<int, 4> js{0, 0, 0, 0};
    Vec4 ws = Vec4::Zero();
    int used = 0;
    for (int k = 0; k < 4; ++k) {
      const int node = raw.nodes[v][k];
      if (node < 0 || raw.weights[v][k] <= 0.0) continue;
      placed += raw.weights[v][k] * (vertex_map(raw.skin[v], node) * raw.positions[v].homogeneous()).head<3>();
      const int j = skeleton_joint(node);
      if (j < 0) continue;
      js[used] = j;
      ws[used++] = raw.weights[v][k];
    }
    if (ws.sum() > 0.0) {
      ws /= ws.sum();
    } else {
      placed = (placement * raw.positions[v].homogeneous()).head<3>();
    }
    skin.positions.push_back(placed);
    skin.joints.push_back(js);
    skin.weights.push_back(ws);
  }

  return skin;
}

}  // namespace untangle::io

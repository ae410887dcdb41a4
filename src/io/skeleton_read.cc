// The skeleton of a character file: which skins make up its body, which joint nodes form the
// skeleton tree, and the bind pose (from the inverse bind matrices) it rests in.
#include <algorithm>
#include <cmath>
#include <deque>
#include <set>

#include "io/accessor.h"
#include "io/node_transform.h"
#include "io/read_parts.h"

namespace untangle::io {

namespace {

// A joint node's extras: limits_deg, radius, tip and tip_radius (README.md, "What it reads").
StatusOr<JointExtras> read_joint_extras(const tinygltf::Model& m, int n, rig::Joint& joint, const std::string& path) {
  JointExtras out;
  const tinygltf::Value& extras = m.nodes[n].extras;
  auto bad = [&] {
    return file_error(
        path,
        node_label(m, n) + ": extras.limits_deg must be [[xlo, xhi], [ylo, yhi], [zlo, zhi]] in degrees with lo <= hi");
  };
  // tinygltf's Value drops null, [] and {} (a joint would lose its limits, or its ranges shift to
  // other axes): a member that held one is refused; the Value holds any other as written.
  if (extras_dropped_in(m.nodes[n], "limits_deg")) return bad();
  if (!extras.IsObject()) return out;
  if (extras.Has("limits_deg")) {
    const tinygltf::Value& v = extras.Get("limits_deg");
    if (!v.IsArray() || v.ArrayLen() != 3) return bad();
    for (int a = 0; a < 3; ++a) {
      const tinygltf::Value& range = v.Get(a);
      if (!range.IsArray() || range.ArrayLen() != 2 || !range.Get(0).IsNumber() || !range.Get(1).IsNumber())
        return bad();
      const double lo = range.Get(0).GetNumberAsDouble(), hi = range.Get(1).GetNumberAsDouble();
      if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) return bad();
      joint.limits[a].lo = lo * kDegToRad;
      joint.limits[a].hi = hi * kDegToRad;
    }
    joint.has_limits = true;
  }
  auto length = [&](const char* key) -> StatusOr<double> {
    const tinygltf::Value& v = extras.Get(key);
    if (!v.IsNumber() || !std::isfinite(v.GetNumberAsDouble()) || v.GetNumberAsDouble() < 0.0)
      return file_error(path, node_label(m, n) + ": extras." + key + " must be a number >= 0 (metres)");
    return v.GetNumberAsDouble();
  };
  if (extras.Has("radius")) {
    auto r = length("radius");
    if (!r.is_ok()) return r.status();
    joint.radius = *r;
    out.has_radius = true;
  }
  if (extras.Has("tip") || extras.Has("tip_radius")) {
    const tinygltf::Value& v = extras.Get("tip");
    auto bad_tip = [&] {
      return file_error(path, node_label(m, n) +
                                  ": extras.tip must be [x, y, z] (the far end in the node's own units) beside "
                                  "extras.tip_radius (metres)");
    };
    if (!extras.Has("tip") || !extras.Has("tip_radius") || !v.IsArray() || v.ArrayLen() != 3) return bad_tip();
    for (int a = 0; a < 3; ++a) {
      if (!v.Get(a).IsNumber() || !std::isfinite(v.Get(a).GetNumberAsDouble())) return bad_tip();
      out.tip_in_node[a] = v.Get(a).GetNumberAsDouble();
    }
    auto r = length("tip_radius");
    if (!r.is_ok()) return r.status();
    joint.tip_radius = *r;
    out.has_tip = true;
  }
  return out;
}

// Relative precision of float inverse bind matrices, with room for the inversion.
constexpr double kFloatBindSlack = 1e-5;

// A joint node's rigid frame at bind time: rotation, uniform scale, origin (in bind space).
StatusOr<Similarity> bind_frame(const Mat4& bind, const tinygltf::Model& m, int n, const std::string& path) {
  return decompose_similarity(bind, path, "the bind matrix (inverse of the inverse bind matrix) of " + node_label(m, n));
}

}  // namespace

// The skins of one character: the one the first skinned mesh node uses (else skin 0), and every
// other skin used by a mesh that shares a joint with those (Ready Player Me and Blender split one
// body into several skinned meshes, often one skin each). Skins of other characters are left out.
namespace {
StatusOr<std::vector<int>> character_skin_list(const tinygltf::Model& m, const std::string& path,
                                           std::vector<std::string>* notes) {
  std::vector<int> used;
  for (int n = 0; n < static_cast<int>(m.nodes.size()); ++n) {
    const tinygltf::Node& node = m.nodes[n];
    if (node.mesh < 0 || node.skin < 0) continue;  // node.skin in range: check_references
    if (std::find(used.begin(), used.end(), node.skin) == used.end()) used.push_back(node.skin);
  }
  if (m.skins.empty()) return file_error(path, "has no skin: Untangle needs a rigged character");
  if (used.empty()) return std::vector<int>{0};
  std::vector<int> chosen{used[0]};
  std::set<int> joints(m.skins[used[0]].joints.begin(), m.skins[used[0]].joints.end());
  for (bool grew = true; grew;) {
    grew = false;
    for (const int s : used) {
      if (std::find(chosen.begin(), chosen.end(), s) != chosen.end()) continue;
      const std::vector<int>& js = m.skins[s].joints;
      if (std::none_of(js.begin(), js.end(), [&](int n) { return joints.count(n) > 0; })) continue;
      chosen.push_back(s);
      joints.insert(js.begin(), js.end());
      grew = true;
    }
  }
  for (const int s : used)
    if (std::find(chosen.begin(), chosen.end(), s) == chosen.end() && notes)
      notes->push_back("left out " + skin_label(m, s) + ": it shares no joint with the character's skeleton");
  return chosen;
}

}  // namespace

// Each skin's inverse bind matrices by node (empty for a skin without them: the spec's identity).
StatusOr<std::map<int, Mat4>> inverse_binds_of(const tinygltf::Model& m, int skin, const std::string& path) {
  const tinygltf::Skin& s = m.skins[skin];
  std::map<int, Mat4> out;
  if (s.inverseBindMatrices < 0) return out;
  const std::string what = "inverse bind matrices of " + skin_label(m, skin);
  auto data = read_accessor(m, s.inverseBindMatrices, {{TINYGLTF_TYPE_MAT4}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false},
                            path, what);
  if (!data.is_ok()) return data.status();
  if (data->count < s.joints.size())
    return file_error(path, "accessor " + std::to_string(s.inverseBindMatrices) + " (" + what + ") has " +
                                std::to_string(data->count) + " matrices for " + std::to_string(s.joints.size()) + " joints");
  for (size_t k = 0; k < s.joints.size(); ++k) {
    const int n = s.joints[k];  // in range: check_references checked
    if (out.count(n)) return file_error(path, skin_label(m, skin) + " lists " + node_label(m, n) + " twice");
    const Mat4 ibm = Eigen::Map<const Mat4>(data->values.data() + 16 * k);  // column-major, like Eigen
    if (std::abs(ibm.topLeftCorner<3, 3>().determinant()) < 1e-12)
      return file_error(path, what + ": the matrix of " + node_label(m, n) + " is singular");
    out[n] = ibm;
  }
  return out;
}

StatusOr<CharacterSkins> read_character_skins(const tinygltf::Model& m, int max_joints, const std::string& path,
                                             std::vector<std::string>* notes) {
  auto list = character_skin_list(m, path, notes);
  if (!list.is_ok()) return list.status();
  // Before any per-joint work: a skeleton too large to solve is refused at once.
  if (Status s = check_joint_count(m, *list, max_joints, path); !s.is_ok()) return s;
  CharacterSkins out;
  out.skins = std::move(*list);
  for (const int s : out.skins) {
    if (m.skins[s].joints.empty()) return file_error(path, skin_label(m, s) + " has no joints");
    auto binds = inverse_binds_of(m, s, path);
    if (!binds.is_ok()) return binds.status();
    out.inverse_bind[s] = std::move(*binds);
  }
  return out;
}

// Which joint nodes form the skeleton, in topological order (BFS from the root, children in node
// order, so the order does not depend on how the skins list their joints).
//
// The root is the lowest common ancestor of the joints that move skin; joints above it (a control
// root, the armature) are folded into the root frame. Helpers are left out: joints that move no
// skin, have no joint below them that does, and hang under a joint that moves none either (IK
// targets and poles, controls, sockets). An end bone under a skinned joint stays: it ends that
// joint's bone. A skin with no weighted vertex keeps every joint and needs them to form one tree.
StatusOr<std::vector<int>> skeleton_nodes(const tinygltf::Model& m, const std::vector<int>& skins,
                                          const std::vector<int>& parents, const std::vector<bool>& weighted,
                                          const std::string& path, std::vector<std::string>* notes) {
  std::vector<bool> is_joint(m.nodes.size(), false);
  for (const int s : skins)
    for (const int n : m.skins[s].joints) is_joint[n] = true;
  const int node_count = static_cast<int>(m.nodes.size());
  std::vector<bool> below(node_count, false);  // the node or a joint node under it moves skin
  for (int n = 0; n < node_count; ++n)
    if (is_joint[n] && weighted[n])
      for (int a = n; a >= 0 && !below[a]; a = parents[a]) below[a] = true;
  int root = -1;
  std::vector<int> roots;
  const bool any_weight = std::find(below.begin(), below.end(), true) != below.end();
  if (any_weight) {
    // Descend from the top while exactly one child leads to skin, stopping at a joint that moves
    // skin itself or branches.
    for (int n = 0; n < node_count; ++n)
      if (parents[n] < 0 && below[n]) roots.push_back(n);
    if (roots.size() == 1) {
      int n = roots[0];
      for (;;) {
        if (is_joint[n] && weighted[n]) break;
        std::vector<int> next;
        for (const int c : m.nodes[n].children)
          if (below[c]) next.push_back(c);
        if (next.size() != 1) break;
        n = next[0];
      }
      root = n;
      if (!is_joint[root]) roots = {root};
    }
  } else {
    for (int n = 0; n < node_count; ++n)
      if (is_joint[n] && (parents[n] < 0 || !is_joint[parents[n]])) roots.push_back(n);
    if (roots.size() == 1) root = roots[0];
  }
  if (root < 0 || !is_joint[root]) {
    std::vector<std::string> names;
    for (int n = 0; n < node_count; ++n)
      if (is_joint[n] && (any_weight ? weighted[n] : true) && (parents[n] < 0 || !is_joint[parents[n]]))
        names.push_back(node_label(m, n));
    return file_error(path, std::string(any_weight ? "the joints that move its skin" : "its skin's joints") +
                                " do not hang under one joint (" + join_names(names) +
                                "): Untangle needs one skeleton tree");
  }
  std::vector<int> order;
  std::vector<std::string> helpers;
  std::deque<int> queue{root};
  while (!queue.empty()) {
    const int n = queue.front();
    queue.pop_front();
    order.push_back(n);
    std::vector<int> children;
    for (const int c : m.nodes[n].children) {
      if (!is_joint[c]) continue;
      if (any_weight && !below[c] && !weighted[n]) {
        helpers.push_back(node_label(m, c));
        continue;
      }
      children.push_back(c);
    }
    std::sort(children.begin(), children.end());
    queue.insert(queue.end(), children.begin(), children.end());
  }
  if (notes) {
    std::vector<std::string> outside;
    for (int n = 0; n < node_count; ++n) {
      if (!is_joint[n] || n == root) continue;
      bool under_root = false;
      for (int a = parents[n]; a >= 0; a = parents[a]) under_root = under_root || a == root;
      if (!under_root) outside.push_back(node_label(m, n));
    }
    if (!helpers.empty() || !outside.empty())
      notes->push_back("left out of the skeleton (they move no skin: IK targets, poles, controls, sockets, or joints "
                       "above the body): " + join_names(helpers) + (helpers.empty() || outside.empty() ? "" : ", ") +
                       join_names(outside));
  }
  return order;
}

StatusOr<BindSkeleton> read_bind_skeleton(const tinygltf::Model& m, const CharacterSkins& skins,
                                          const std::vector<int>& parents, const std::vector<Mat4>& world,
                                          const std::vector<bool>& weighted, const std::vector<int>& joint_nodes,
                                          const std::string& path, std::vector<std::string>* notes) {
  BindSkeleton out;
  SkeletonMap& map = out.map;
  map.joint_nodes = joint_nodes;
  const int count = static_cast<int>(map.joint_nodes.size());
  map.node_to_joint.assign(m.nodes.size(), -1);
  for (int j = 0; j < count; ++j) map.node_to_joint[map.joint_nodes[j]] = j;
  const auto& ibm = skins.inverse_bind;
  std::map<int, Mat4>& bind = out.bind;
  // The bind pose, from the inverse bind matrices alone (never from the file's node values, so a
  // character's capsules do not depend on which pose file of it is read). The first skin listing a
  // joint gives its bind; a file without inverse bind matrices is bound in the pose it is in.
  for (const int s : skins.skins)
    for (const auto& [n, matrix] : ibm.at(s))
      if (!bind.count(n)) bind[n] = matrix.inverse();
  const bool from_file_pose = bind.empty();
  if (from_file_pose) {
    for (const int s : skins.skins)
      for (const int n : m.skins[s].joints) bind[n] = world[n];
    notes->push_back("the skin has no inverse bind matrices: it is bound in the pose the file is in");
  }
  for (const int n : map.joint_nodes)
    if (!bind.count(n))
      return file_error(path, node_label(m, n) + " is a joint of the skeleton without an inverse bind matrix");

  const int root_node = map.joint_nodes[0];
  Similarity frame;
  std::vector<std::string> folded;
  for (int a = parents[root_node]; a >= 0; a = parents[a]) {
    auto local = decompose_similarity(node_matrix(m.nodes[a]), path, node_label(m, a) + " (above the root joint)");
    if (!local.is_ok()) return local.status();
    folded.push_back(node_label(m, a));
  }
  if (parents[root_node] >= 0) {
    auto f = decompose_similarity(world[parents[root_node]], path, "the transform above the root joint");
    if (!f.is_ok()) return f.status();
    frame = *f;
    notes->push_back("folded " + join_names(folded) + " above the root joint into the root frame");
  }

  // The rest pose (q = 0) puts the root where the file has it; `placement` carries bind space there.
  const Mat4 placement = out.placement = world[root_node] * bind[root_node].inverse();
  auto placement_sim = decompose_similarity(placement, path, "the placement of the bind pose (" +
                                                                 node_label(m, root_node) + "'s world transform "
                                                                 "against its bind matrix)");
  if (!placement_sim.is_ok()) return placement_sim.status();

  std::vector<rig::Joint>& joints = out.joints;
  joints.assign(count, rig::Joint{});
  std::vector<JointExtras>& extras = out.extras;
  extras.assign(count, JointExtras{});
  std::vector<Similarity> bind_sim(count);
  std::vector<double> node_scale_below(count, 1.0);  // accumulated node scales: the file's own metres
  out.node_scale.assign(count, 1.0);
  bool scaled = std::abs(placement_sim->scale - 1.0) > 1e-9;
  for (int j = 0; j < count; ++j) {
    const int n = map.joint_nodes[j];
    auto trs = node_trs(m, n, path);
    if (!trs.is_ok()) return trs.status();
    if (!is_uniform_scale(trs->scale))
      return file_error(path, node_label(m, n) + " (a joint) has a non-uniform scale: Untangle needs uniform scales on joints");
    auto b = bind_frame(bind[n], m, n, path);
    if (!b.is_ok()) return b.status();
    bind_sim[j] = *b;
    rig::Joint& joint = joints[j];
    joint.name = m.nodes[n].name.empty() ? "node" + std::to_string(n) : m.nodes[n].name;
    joint.parent = j == 0 ? -1 : map.node_to_joint[parents[n]];
    out.node_scale[j] = placement_sim->scale * b->scale;
    const double above = j == 0 ? frame.scale : node_scale_below[joint.parent];
    node_scale_below[j] = above * trs->scale.mean();
    if (j == 0) {
      joint.offset = frame.scale * trs->translation;
      joint.rest = trs->rotation;
    } else {
      const Similarity& p = bind_sim[joint.parent];
      joint.offset = placement_sim->scale * (p.rotation.transpose() * (b->translation - p.translation));
      joint.rest = Quat(nearest_rotation(p.rotation.transpose() * b->rotation)).normalized();
      // Inverse bind matrices are floats; where the node's own translation is the same bone to
      // float precision, keep its exact value (a pose file that moves the bone does not agree).
      const Vec3 node_offset = above * trs->translation;
      const double float_slack = kFloatBindSlack * placement_sim->scale * (b->translation.norm() + p.translation.norm());
      if ((node_offset - joint.offset).norm() <= float_slack + 1e-12) joint.offset = node_offset;
    }
    scaled = scaled || std::abs(out.node_scale[j] - 1.0) > 1e-9;
    map.node_rotation.push_back(trs->rotation);
    auto e = read_joint_extras(m, n, joint, path);
    if (!e.is_ok()) return e.status();
    extras[j] = *e;
    if (e->has_tip) joint.tip = out.node_scale[j] * e->tip_in_node;
  }
  if (scaled) notes->push_back("multiplied node and bind scales into the bone lengths so that the skeleton is in metres");

  out.root_frame.linear() = frame.rotation;
  out.root_frame.translation() = frame.translation;
  // Joints that move no skin and have none below them (end bones) never move: turning them
  // changes nothing the solver sees.
  const bool any_weight = std::find(weighted.begin(), weighted.end(), true) != weighted.end();
  for (int j = count - 1; j >= 0 && any_weight; --j) {
    bool moves_skin = weighted[map.joint_nodes[j]];
    for (int c = j + 1; c < count && !moves_skin; ++c)
      if (joints[c].parent == j && !joints[c].fixed) moves_skin = true;
    joints[j].fixed = !moves_skin;
  }
  return out;
}

}  // namespace untangle::io

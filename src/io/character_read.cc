// load_character: the skeleton from the skin's joints, then the skin mesh, radii and animations.
#include <algorithm>
#include <cmath>
#include <deque>

#include "io/accessor.h"
#include "io/character.h"
#include "io/node_transform.h"
#include "io/read_parts.h"
#include "mesh/capsule_fit.h"
#include "rig/forward_kinematics.h"

namespace untangle::io {

namespace {

// The skin Untangle works on: the one the first skinned mesh node uses, else the first skin.
StatusOr<int> choose_skin(const tinygltf::Model& m, const std::string& path) {
  for (int n = 0; n < static_cast<int>(m.nodes.size()); ++n) {
    const tinygltf::Node& node = m.nodes[n];
    if (node.mesh < 0 || node.skin < 0) continue;
    if (node.skin >= static_cast<int>(m.skins.size()))
      return file_error(path, node_label(m, n) + " uses skin " + std::to_string(node.skin) + ", which does not exist");
    return node.skin;
  }
  if (m.skins.empty()) return file_error(path, "has no skin: Untangle needs a rigged character");
  return 0;
}

std::string skin_label(const tinygltf::Model& m, int skin) {
  return "skin " + std::to_string(skin) + (m.skins[skin].name.empty() ? "" : " '" + m.skins[skin].name + "'");
}

// Joints in topological order: BFS from the root, children in node order, so that the order
// does not depend on how the file happens to list the skin's joints.
StatusOr<std::vector<int>> order_joints(const tinygltf::Model& m, int skin, const std::vector<int>& parents,
                                        const std::string& path) {
  const std::vector<int>& joints = m.skins[skin].joints;
  if (joints.empty()) return file_error(path, skin_label(m, skin) + " has no joints");
  std::vector<bool> is_joint(m.nodes.size(), false);
  for (const int n : joints) {
    if (n < 0 || n >= static_cast<int>(m.nodes.size()))
      return file_error(path, skin_label(m, skin) + " lists joint node " + std::to_string(n) + ", which does not exist");
    if (is_joint[n]) return file_error(path, skin_label(m, skin) + " lists " + node_label(m, n) + " twice");
    is_joint[n] = true;
  }
  std::vector<int> roots;
  for (const int n : joints)
    if (parents[n] < 0 || !is_joint[parents[n]]) roots.push_back(n);
  if (roots.size() != 1) {
    std::string names;
    for (const int r : roots) names += (names.empty() ? "" : ", ") + node_label(m, r);
    return file_error(path, skin_label(m, skin) + " has " + std::to_string(roots.size()) +
                                " root joints (" + names + "): Untangle needs the joints to form one tree");
  }
  std::vector<int> order;
  std::deque<int> queue{roots[0]};
  while (!queue.empty()) {
    const int n = queue.front();
    queue.pop_front();
    order.push_back(n);
    std::vector<int> children;
    for (const int c : m.nodes[n].children)
      if (is_joint[c]) children.push_back(c);
    std::sort(children.begin(), children.end());
    queue.insert(queue.end(), children.begin(), children.end());
  }
  return order;
}

// extras.limits_deg and extras.radius of a joint node.
Status read_joint_extras(const tinygltf::Model& m, int n, rig::Joint& joint, bool& has_radius, const std::string& path) {
  has_radius = false;
  const tinygltf::Value& extras = m.nodes[n].extras;
  if (!extras.IsObject()) return Status::ok();
  if (extras.Has("limits_deg")) {
    const tinygltf::Value& v = extras.Get("limits_deg");
    const Status bad = file_error(path, node_label(m, n) +
                                            ": extras.limits_deg must be [[xlo, xhi], [ylo, yhi], [zlo, zhi]] "
                                            "in degrees with lo <= hi");
    if (!v.IsArray() || v.ArrayLen() != 3) return bad;
    for (int a = 0; a < 3; ++a) {
      const tinygltf::Value& range = v.Get(a);
      if (!range.IsArray() || range.ArrayLen() != 2 || !range.Get(0).IsNumber() || !range.Get(1).IsNumber()) return bad;
      const double lo = range.Get(0).GetNumberAsDouble(), hi = range.Get(1).GetNumberAsDouble();
      if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) return bad;
      joint.limits[a].lo = lo * kDegToRad;
      joint.limits[a].hi = hi * kDegToRad;
    }
    joint.has_limits = true;
  }
  if (extras.Has("radius")) {
    const tinygltf::Value& v = extras.Get("radius");
    if (!v.IsNumber() || !std::isfinite(v.GetNumberAsDouble()) || v.GetNumberAsDouble() < 0.0)
      return file_error(path, node_label(m, n) + ": extras.radius must be a number >= 0 (metres)");
    joint.radius = v.GetNumberAsDouble();
    has_radius = true;
  }
  return Status::ok();
}

// The bind matrices (inverse of each IBM), indexed like skin.joints; empty without IBMs.
StatusOr<std::vector<Mat4>> bind_matrices(const tinygltf::Model& m, int skin, const std::string& path) {
  const tinygltf::Skin& s = m.skins[skin];
  if (s.inverseBindMatrices < 0) return std::vector<Mat4>{};
  const std::string what = "inverse bind matrices of " + skin_label(m, skin);
  auto data = read_accessor(m, s.inverseBindMatrices, {{TINYGLTF_TYPE_MAT4}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false},
                            path, what);
  if (!data.is_ok()) return data.status();
  if (data->count < s.joints.size())
    return file_error(path, "accessor " + std::to_string(s.inverseBindMatrices) + " (" + what + ") has " +
                                std::to_string(data->count) + " matrices for " + std::to_string(s.joints.size()) + " joints");
  std::vector<Mat4> bind(s.joints.size());
  for (size_t k = 0; k < s.joints.size(); ++k) {
    const Mat4 ibm = Eigen::Map<const Mat4>(data->values.data() + 16 * k);  // column-major, like Eigen
    if (std::abs(ibm.topLeftCorner<3, 3>().determinant()) < 1e-12)
      return file_error(path, what + ": the matrix of " + node_label(m, s.joints[k]) + " is singular");
    bind[k] = ibm.inverse();
  }
  return bind;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

StatusOr<Character> load_character(const std::string& path) {
  auto doc_or = read_document(path);
  if (!doc_or.is_ok()) return doc_or.status();
  const std::shared_ptr<Document> doc = *doc_or;
  const tinygltf::Model& m = doc->model;
  Character ch;
  ch.path = path;
  ch.notes = doc->notes;

  if (Status s = check_node_values(m, path); !s.is_ok()) return s;
  auto parents_or = node_parents(m, path);
  if (!parents_or.is_ok()) return parents_or.status();
  const std::vector<int>& parents = *parents_or;
  auto skin_or = choose_skin(m, path);
  if (!skin_or.is_ok()) return skin_or.status();
  const int skin = *skin_or;
  auto order_or = order_joints(m, skin, parents, path);
  if (!order_or.is_ok()) return order_or.status();

  SkeletonMap map;
  map.skin = skin;
  map.joint_nodes = *order_or;
  const int count = static_cast<int>(map.joint_nodes.size());
  map.node_to_joint.assign(m.nodes.size(), -1);
  for (int j = 0; j < count; ++j) map.node_to_joint[map.joint_nodes[j]] = j;
  for (const int n : m.skins[skin].joints) map.skin_to_joint.push_back(map.node_to_joint[n]);

  // Non-joint ancestors of the root become the root frame; their uniform scale goes into offsets.
  const std::vector<Mat4> world = world_matrices(m, parents);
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
    ch.notes.push_back("folded " + join_names(folded) + " above the root joint into the root frame");
  }

  auto bind_or = bind_matrices(m, skin, path);
  if (!bind_or.is_ok()) return bind_or.status();
  const std::vector<Mat4>& bind = *bind_or;  // indexed like skin.joints
  std::vector<int> joint_to_skin(count);
  for (size_t k = 0; k < map.skin_to_joint.size(); ++k) joint_to_skin[map.skin_to_joint[k]] = static_cast<int>(k);

  std::vector<rig::Joint> joints(count);
  std::vector<double> scale_below(count);  // accumulated scale of each joint's frame
  std::vector<bool> has_radius(count, false);
  bool scaled = std::abs(frame.scale - 1.0) > 1e-9;
  for (int j = 0; j < count; ++j) {
    const int n = map.joint_nodes[j];
    auto trs = node_trs(m, n, path);
    if (!trs.is_ok()) return trs.status();
    if (!is_uniform_scale(trs->scale))
      return file_error(path, node_label(m, n) + " (a joint) has a non-uniform scale: Untangle needs uniform scales on joints");
    rig::Joint& joint = joints[j];
    joint.name = m.nodes[n].name.empty() ? "node" + std::to_string(n) : m.nodes[n].name;
    joint.parent = j == 0 ? -1 : map.node_to_joint[parents[n]];
    const double above = j == 0 ? frame.scale : scale_below[joint.parent];
    joint.offset = above * trs->translation;
    scale_below[j] = above * trs->scale.mean();
    scaled = scaled || std::abs(trs->scale.mean() - 1.0) > 1e-9;
    if (j == 0 || bind.empty()) {
      joint.rest = j == 0 ? trs->rotation : Quat::Identity();
    } else {
      const Mat4 relative = bind[joint_to_skin[joint.parent]].inverse() * bind[joint_to_skin[j]];
      joint.rest = Quat(nearest_rotation(relative.topLeftCorner<3, 3>())).normalized();
    }
    map.node_rotation.push_back(trs->rotation);
    bool radius = false;
    if (Status s = read_joint_extras(m, n, joint, radius, path); !s.is_ok()) return s;
    has_radius[j] = radius;
  }
  if (scaled) ch.notes.push_back("multiplied node scales into the joint offsets so that the skeleton is in metres");
  if (bind.empty()) ch.notes.push_back("the skin has no inverse bind matrices: rest rotations are identity");

  Eigen::Isometry3d root_frame = Eigen::Isometry3d::Identity();
  root_frame.linear() = frame.rotation;
  root_frame.translation() = frame.translation;
  ch.skeleton = rig::Skeleton(joints, root_frame);
  ch.pose = VecX::Zero(ch.skeleton.coordinate_count());
  for (int j = 0; j < count; ++j)
    ch.pose.segment<3>(3 * j) = rig::coordinates_from_local_rotation(ch.skeleton.joint(j), map.node_rotation[j]);

  auto skin_mesh = read_skin_mesh(*doc, map, world, &ch.notes);
  if (!skin_mesh.is_ok()) return skin_mesh.status();
  ch.skin = std::move(*skin_mesh);

  // Radii the file does not give come from the skin (the root has no segment, so needs none).
  ch.radius_fitted.assign(count, false);
  std::vector<int> missing;
  for (int j = 1; j < count; ++j)
    if (!has_radius[j]) missing.push_back(j);
  if (!missing.empty()) {
    std::vector<std::string> fit_notes;
    // Area-weighted (OpenMesh one-ring areas), so a densely tessellated face or hand does not
    // outvote the rest of its limb; a skin without triangles falls back to counting vertices.
    const std::vector<double> fitted = mesh::fit_capsule_radii_area_weighted(ch.skeleton, ch.skin, &fit_notes);
    std::vector<std::string> names, unsupported;
    for (const int j : missing) {
      if (fitted[j] >= 0.0) {
        joints[j].radius = fitted[j];
        ch.radius_fitted[j] = true;
        names.push_back(joints[j].name);
      } else {
        unsupported.push_back(joints[j].name);
      }
    }
    ch.skeleton = rig::Skeleton(joints, root_frame);
    if (!names.empty()) ch.notes.push_back("fitted capsule radii from the skin for " + join_names(names));
    if (!unsupported.empty()) ch.notes.push_back("no radius given or fitted for " + join_names(unsupported));
    // The fitter speaks of every segment; keep what it says about the ones it was asked for.
    for (const std::string& note : fit_notes)
      for (const int j : missing)
        if (note.find("'" + joints[j].name + "'") != std::string::npos) {
          ch.notes.push_back(note);
          break;
        }
  }

  auto animations = read_animations(*doc, map, &ch.notes);
  if (!animations.is_ok()) return animations.status();
  ch.animations = std::move(*animations);
  ch.joint_nodes = map.joint_nodes;
  ch.document = doc;
  return ch;
}

}  // namespace untangle::io

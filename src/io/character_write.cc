// save_character_model: a tinygltf model built from scratch, then the same packing and
// validator fix-ups as every other file io writes.
#include "io/character_write.h"

#include <algorithm>
#include <cmath>

#include "io/atomic_file.h"
#include "io/buffer_pack.h"
#include "io/document.h"
#include "io/write_parts.h"

namespace untangle::io {

namespace {

// World rest frame of every joint: identity rotations, or bone-aligned ones (+Y to the first
// child; a leaf keeps its parent's frame).
std::vector<Mat3> world_rest_rotations(const mesh::CharacterModel& model, const std::vector<Vec3>& p, bool aligned) {
  const size_t n = model.joints.size();
  std::vector<Mat3> w(n, Mat3::Identity());
  if (!aligned) return w;
  for (size_t j = 0; j < n; ++j) {
    int child = -1;
    for (size_t c = j + 1; c < n && child < 0; ++c)
      if (model.joints[c].parent == static_cast<int>(j) && (p[c] - p[j]).norm() > 1e-9) child = static_cast<int>(c);
    if (child < 0) {
      w[j] = model.joints[j].parent >= 0 ? w[model.joints[j].parent] : Mat3::Identity();
      continue;
    }
    const Vec3 y = (p[child] - p[j]).normalized();
    // Deterministic roll: x lies in the plane normal to y, toward world +Z unless y is near it.
    const Vec3 ref = std::abs(y.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
    const Vec3 x = y.cross(ref).normalized();
    w[j].col(0) = x;
    w[j].col(1) = y;
    w[j].col(2) = x.cross(y);
  }
  return w;
}

std::vector<double> quat_values(const Quat& q) {
  const Quat u = q.normalized();
  return {u.x(), u.y(), u.z(), u.w()};
}

tinygltf::Value limits_value(const rig::Joint& joint) {
  tinygltf::Value::Array axes;
  for (int a = 0; a < 3; ++a) {
    const double lo = std::isfinite(joint.limits[a].lo) ? joint.limits[a].lo * kRadToDeg : -180.0;
    const double hi = std::isfinite(joint.limits[a].hi) ? joint.limits[a].hi * kRadToDeg : 180.0;
    // Rounded to 1e-9 degree: the radian round trip must not leave 89.99999999999999 in the file.
    axes.push_back(tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(std::round(lo * 1e9) / 1e9),
                                                          tinygltf::Value(std::round(hi * 1e9) / 1e9)}));
  }
  return tinygltf::Value(axes);
}

int add_accessor(tinygltf::Model& m, int view, int component, int type, size_t count, bool normalized = false) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = component;
  a.type = type;
  a.count = count;
  a.normalized = normalized;
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size()) - 1;
}

Status check_model(const mesh::CharacterModel& model, const std::string& path) {
  const size_t n = model.joints.size(), v = model.skin.positions.size();
  if (n == 0) return invalid_input(path + ": the character has no joints");
  if (n > 65535) return invalid_input(path + ": too many joints");
  for (size_t j = 0; j < n; ++j)
    if ((j == 0) != (model.joints[j].parent < 0) || model.joints[j].parent >= static_cast<int>(j))
      return invalid_input(path + ": joint '" + model.joints[j].name + "' comes before its parent");
  if (model.skin.joints.size() != v || model.skin.weights.size() != v || model.normals.size() != v)
    return invalid_input(path + ": the mesh's attributes differ in length");
  for (size_t i = 0; i < v; ++i) {
    if (std::abs(model.skin.weights[i].sum() - 1.0) > 1e-6)
      return invalid_input(path + ": vertex " + std::to_string(i) + " has weights that do not sum to 1");
    for (const int j : model.skin.joints[i])
      if (j < 0 || j >= static_cast<int>(n)) return invalid_input(path + ": a vertex names a joint out of range");
  }
  for (const auto& t : model.skin.triangles)
    for (const int i : t)
      if (i < 0 || i >= static_cast<int>(v)) return invalid_input(path + ": a triangle names a vertex out of range");
  return Status::ok();
}

}  // namespace

Status build_character_gltf(const mesh::CharacterModel& model, const std::string& path, const WriteStyle& style,
                            tinygltf::Model& m, int* first_joint_node_out) {
  if (Status s = check_model(model, path); !s.is_ok()) return s;
  const std::vector<Vec3> p = mesh::rest_positions(model.joints);
  const std::vector<Mat3> w = world_rest_rotations(model, p, style.bone_aligned);
  const Mat3 ra = style.armature ? style.armature_rotation.normalized().toRotationMatrix() : Mat3::Identity();
  const double sa = style.armature ? style.armature_scale : 1.0;
  const size_t n = model.joints.size();

  m = tinygltf::Model();
  m.asset.version = "2.0";
  m.asset.generator = style.generator;
  const bool control = !style.control_root.empty();
  const int top_node = style.armature ? 0 : -1;
  const int control_node = control ? (style.armature ? 1 : 0) : -1;
  const int first_joint_node = (style.armature ? 1 : 0) + (control ? 1 : 0);
  if (style.armature) {
    tinygltf::Node arm;
    arm.name = style.armature_name;
    if (!style.armature_rotation.isApprox(Quat::Identity())) arm.rotation = quat_values(style.armature_rotation);
    if (sa != 1.0) arm.scale = {sa, sa, sa};
    arm.children = {control ? control_node : first_joint_node};
    m.nodes.push_back(arm);
  }
  if (control) {
    tinygltf::Node root;
    root.name = style.control_root;
    root.children = {first_joint_node};
    m.nodes.push_back(root);
  }
  for (size_t j = 0; j < n; ++j) {
    const rig::Joint& joint = model.joints[j];
    tinygltf::Node node;
    if (!style.unnamed_joints) node.name = style.prefix + joint.name;
    Vec3 t;
    Mat3 r;
    if (joint.parent < 0) {
      t = ra.transpose() * p[j] / sa;
      r = ra.transpose() * w[j];
    } else {
      t = w[joint.parent].transpose() * (p[j] - p[joint.parent]) / sa;
      r = w[joint.parent].transpose() * w[j];
    }
    node.translation = {t.x(), t.y(), t.z()};
    if (!r.isIdentity(1e-12)) node.rotation = quat_values(Quat(r));
    for (size_t c = j + 1; c < n; ++c)
      if (model.joints[c].parent == static_cast<int>(j)) node.children.push_back(first_joint_node + static_cast<int>(c));
    tinygltf::Value::Object extras;
    if (style.radius_extras && j > 0 && joint.radius >= 0.0) extras["radius"] = tinygltf::Value(joint.radius);
    // A tip in the joint node's own frame (the model's rest rotations are identity, so the joint's
    // frame is the world's, turned into the node's by its bone-aligned frame and the armature scale).
    if (style.radius_extras && joint.tip_radius >= 0.0) {
      const Vec3 tip = w[j].transpose() * joint.tip / sa;
      extras["tip"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(tip.x()), tinygltf::Value(tip.y()), tinygltf::Value(tip.z())});
      extras["tip_radius"] = tinygltf::Value(joint.tip_radius);
    }
    if (style.limit_extras && (joint.has_limits || j == 0)) extras["limits_deg"] = limits_value(joint);
    if (!extras.empty()) node.extras = tinygltf::Value(extras);
    m.nodes.push_back(node);
  }
  // Helpers: their world frame is their parent's, turned nowhere; their node sits inside it.
  std::vector<Mat3> helper_rotation;
  std::vector<Vec3> helper_position;
  for (const HelperJoint& h : style.helpers) {
    int parent = -1;
    for (size_t j = 0; j < n && parent < 0; ++j)
      if (model.joints[j].name == h.parent) parent = static_cast<int>(j);
    if (!h.parent.empty() && parent < 0) return invalid_input(path + ": helper '" + h.name + "' names no joint '" + h.parent + "'");
    tinygltf::Node node;
    node.name = h.name;
    const Vec3 t = parent >= 0 ? Vec3(w[parent].transpose() * (h.position - p[parent]) / sa) : Vec3(ra.transpose() * h.position / sa);
    node.translation = {t.x(), t.y(), t.z()};
    const int index = static_cast<int>(m.nodes.size());
    m.nodes.push_back(node);
    if (parent >= 0) {
      m.nodes[first_joint_node + parent].children.push_back(index);
    } else if (top_node >= 0) {
      m.nodes[top_node].children.push_back(index);
    }
    helper_rotation.push_back(parent >= 0 ? w[parent] : ra);
    helper_position.push_back(h.position);
  }
  const int helper_node0 = first_joint_node + static_cast<int>(n);

  // The mesh lives where the skeleton does: inside the armature, in its units (divided by the bind
  // shape scale, which the inverse bind matrices then carry).
  const double bs = style.bind_shape_scale;
  const Mat3 to_mesh = ra.transpose() / sa;
  const size_t v = model.skin.positions.size();
  std::vector<float> pos(3 * v), nrm(3 * v), wts(4 * v);
  std::vector<uint16_t> jnt(4 * v);
  std::vector<int> dominant(v, 0);
  for (size_t i = 0; i < v; ++i) {
    const Vec3 q = to_mesh * model.skin.positions[i] / bs;
    const Vec3 nn = (ra.transpose() * model.normals[i]).normalized();
    for (int c = 0; c < 3; ++c) {
      pos[3 * i + c] = static_cast<float>(q[c]);
      nrm[3 * i + c] = static_cast<float>(nn[c]);
    }
    // Floats that sum to 1 within float rounding: the remainder goes to the largest weight.
    float sum = 0.f;
    int largest = 0;
    for (int k = 0; k < 4; ++k) {
      const double wk = model.skin.weights[i][k];
      wts[4 * i + k] = static_cast<float>(wk);
      jnt[4 * i + k] = wk > 0.0 ? static_cast<uint16_t>(model.skin.joints[i][k]) : 0;  // validator: no index without weight
      sum += wts[4 * i + k];
      if (wk > model.skin.weights[i][largest]) largest = k;
    }
    wts[4 * i + largest] += 1.f - sum;
    dominant[i] = model.skin.joints[i][largest];
  }
  // Every skin lists the model's joints (rotated by its index, so that skin-local indices differ
  // between skins), the control root and the helpers, with inverse bind matrices.
  Mat4 bind_shape = Mat4::Identity();
  bind_shape.topLeftCorner<3, 3>() *= bs;
  auto inverse_bind = [&](const Mat3& rotation, const Vec3& position) {
    Mat4 world_in_mesh = Mat4::Identity();  // the joint's frame relative to the mesh's space
    world_in_mesh.topLeftCorner<3, 3>() = to_mesh * rotation * sa;
    world_in_mesh.topRightCorner<3, 1>() = to_mesh * position;
    const Mat4 inverse = world_in_mesh.inverse();
    return bs == 1.0 ? inverse : Mat4(inverse * bind_shape);
  };
  const int skins = std::max(1, style.skin_count);
  for (int k = 0; k < skins; ++k) {
    std::vector<int> order;  // model joint index of each skin joint; -1 control root, -2 - h helpers
    for (size_t i = 0; i < n; ++i) order.push_back(static_cast<int>((i + k) % n));
    if (control) order.push_back(-1);
    for (size_t h = 0; h < style.helpers.size(); ++h) order.push_back(-2 - static_cast<int>(h));
    std::vector<int> local(n, 0);
    for (size_t i = 0; i < order.size(); ++i)
      if (order[i] >= 0) local[order[i]] = static_cast<int>(i);
    tinygltf::Skin skin;
    skin.name = model.name + (skins > 1 ? "." + std::to_string(k) : "");
    std::vector<float> ibm;
    for (const int o : order) {
      int node = 0;
      Mat4 inv;
      if (o >= 0) {
        node = first_joint_node + o;
        inv = inverse_bind(w[o], p[o]);
      } else if (o == -1) {
        node = control_node;
        inv = inverse_bind(ra, Vec3::Zero());
      } else {
        const int h = -2 - o;
        node = helper_node0 + h;
        inv = inverse_bind(helper_rotation[h], helper_position[h]);
      }
      skin.joints.push_back(node);
      for (int c = 0; c < 16; ++c) ibm.push_back(static_cast<float>(inv.data()[c]));  // column-major both
    }
    // This skin's share of the mesh: the triangles whose first vertex is dominated by a joint of
    // index k modulo the skin count, with their own vertices.
    std::vector<int> remap(v, -1);
    std::vector<float> kpos, knrm, kwts;
    std::vector<uint16_t> kjnt;
    std::vector<uint32_t> idx;
    auto take = [&](int i) {
      remap[i] = static_cast<int>(kpos.size() / 3);
      kpos.insert(kpos.end(), pos.begin() + 3 * i, pos.begin() + 3 * i + 3);
      knrm.insert(knrm.end(), nrm.begin() + 3 * i, nrm.begin() + 3 * i + 3);
      kwts.insert(kwts.end(), wts.begin() + 4 * i, wts.begin() + 4 * i + 4);
      for (int c = 0; c < 4; ++c) kjnt.push_back(wts[4 * i + c] > 0.f ? static_cast<uint16_t>(local[jnt[4 * i + c]]) : 0);
    };
    if (skins == 1)  // one skin keeps the model's vertex order
      for (size_t i = 0; i < v; ++i) take(static_cast<int>(i));
    for (const auto& t : model.skin.triangles) {
      if (dominant[t[0]] % skins != k) continue;
      for (const int i : t) {
        if (remap[i] < 0) take(i);
        idx.push_back(static_cast<uint32_t>(remap[i]));
      }
    }
    const size_t kv = kpos.size() / 3;
    if (kv == 0) return invalid_input(path + ": skin " + std::to_string(k) + " of " + std::to_string(skins) + " would have no triangle");
    // The smallest index and joint types that fit keep the committed assets small.
    std::vector<uint16_t> idx16(idx.begin(), idx.end());
    std::vector<uint8_t> jnt8(kjnt.begin(), kjnt.end());
    const bool short_indices = kv < 65535, byte_joints = order.size() < 256;
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes["POSITION"] =
        append_float_accessor(m, append_view(m, kpos.data(), kpos.size() * 4), TINYGLTF_TYPE_VEC3, kv, {}, {});
    prim.attributes["NORMAL"] =
        append_float_accessor(m, append_view(m, knrm.data(), knrm.size() * 4), TINYGLTF_TYPE_VEC3, kv, {}, {});
    prim.attributes["JOINTS_0"] =
        byte_joints ? add_accessor(m, append_view(m, jnt8.data(), jnt8.size()), TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                   TINYGLTF_TYPE_VEC4, kv)
                    : add_accessor(m, append_view(m, kjnt.data(), kjnt.size() * 2), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                   TINYGLTF_TYPE_VEC4, kv);
    prim.attributes["WEIGHTS_0"] =
        append_float_accessor(m, append_view(m, kwts.data(), kwts.size() * 4), TINYGLTF_TYPE_VEC4, kv, {}, {});
    prim.indices = short_indices ? add_accessor(m, append_view(m, idx16.data(), idx16.size() * 2),
                                                TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, idx.size())
                                 : add_accessor(m, append_view(m, idx.data(), idx.size() * 4),
                                                TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, idx.size());
    for (const auto& [name, id] : prim.attributes)
      m.bufferViews[m.accessors[id].bufferView].target = TINYGLTF_TARGET_ARRAY_BUFFER;
    m.bufferViews[m.accessors[prim.indices].bufferView].target = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
    prim.material = 0;
    // The skin's common root (glTF: an ancestor of all its joints): the control bone or the first
    // joint, unless a helper of the skin hangs beside them (a parentless IK target), which only the
    // armature holds too (none without one).
    bool loose_helper = false;
    for (const int o : order)
      if (o <= -2 && style.helpers[-2 - o].parent.empty()) loose_helper = true;
    skin.skeleton = loose_helper ? top_node : control ? control_node : first_joint_node;
    skin.inverseBindMatrices = add_accessor(m, append_view(m, ibm.data(), ibm.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                            TINYGLTF_TYPE_MAT4, order.size());
    m.skins.push_back(skin);

    tinygltf::Mesh mesh;
    mesh.name = model.name + (skins > 1 ? "." + std::to_string(k) : "");
    mesh.primitives.push_back(prim);
    m.meshes.push_back(mesh);

    tinygltf::Node body;
    body.name = skins > 1 ? "Body." + std::to_string(k) : "Body";
    body.mesh = static_cast<int>(m.meshes.size()) - 1;
    body.skin = static_cast<int>(m.skins.size()) - 1;
    // glTF's skinning ignores a skinned mesh node's transform; exporters write one all the same.
    if (!style.mesh_node_rotation.isApprox(Quat::Identity())) body.rotation = quat_values(style.mesh_node_rotation);
    if (style.mesh_node_scale != 1.0) body.scale = {style.mesh_node_scale, style.mesh_node_scale, style.mesh_node_scale};
    if (!style.mesh_node_translation.isZero()) {
      const Vec3& t = style.mesh_node_translation;
      body.translation = {t.x(), t.y(), t.z()};
    }
    m.nodes.push_back(body);
  }

  tinygltf::Material mat;
  mat.name = "Skin";
  mat.pbrMetallicRoughness.baseColorFactor = {model.base_color[0], model.base_color[1], model.base_color[2], model.base_color[3]};
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = 0.7;
  m.materials.push_back(mat);

  tinygltf::Scene scene;
  scene.name = "Scene";
  scene.nodes = {0};
  for (int node = helper_node0 + static_cast<int>(style.helpers.size()); node < static_cast<int>(m.nodes.size()); ++node) {
    // Mixamo and Blender keep the mesh under the armature.
    if (style.armature) {
      m.nodes[0].children.push_back(node);
    } else {
      scene.nodes.push_back(node);
    }
  }
  if (!style.armature) {
    for (size_t h = 0; h < style.helpers.size(); ++h)
      if (style.helpers[h].parent.empty()) scene.nodes.push_back(helper_node0 + static_cast<int>(h));
  }
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  if (first_joint_node_out) *first_joint_node_out = first_joint_node;
  return Status::ok();
}

Status save_character_model(const mesh::CharacterModel& model, const std::string& path, const WriteStyle& style,
                            Durability durability) {
  auto format = output_format(path);
  if (!format.is_ok()) return format.status();
  tinygltf::Model m;
  if (Status s = build_character_gltf(model, path, style, m, nullptr); !s.is_ok()) return s;
  return serialize_and_write(m, *format, path, path, durability);
}

}  // namespace untangle::io

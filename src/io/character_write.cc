// save_character_model: a tinygltf model built from scratch, then the same packing and
// validator fix-ups as every other file io writes.
#include "io/character_write.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/atomic_file.h"
#include "io/buffer_pack.h"
#include "io/document.h"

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

Status save_character_model(const mesh::CharacterModel& model, const std::string& path, const WriteStyle& style) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".glb" && ext != ".gltf") return invalid_input(path + ": unknown output format '" + ext + "' (write .glb or .gltf)");
  if (Status s = check_model(model, path); !s.is_ok()) return s;

  const std::vector<Vec3> p = mesh::rest_positions(model.joints);
  const std::vector<Mat3> w = world_rest_rotations(model, p, style.bone_aligned);
  const Mat3 ra = style.armature ? style.armature_rotation.normalized().toRotationMatrix() : Mat3::Identity();
  const double sa = style.armature ? style.armature_scale : 1.0;
  const size_t n = model.joints.size();

  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = style.generator;
  const int first_joint_node = style.armature ? 1 : 0;
  if (style.armature) {
    tinygltf::Node arm;
    arm.name = style.armature_name;
    if (!style.armature_rotation.isApprox(Quat::Identity())) arm.rotation = quat_values(style.armature_rotation);
    if (sa != 1.0) arm.scale = {sa, sa, sa};
    arm.children = {first_joint_node};
    m.nodes.push_back(arm);
  }
  for (size_t j = 0; j < n; ++j) {
    const rig::Joint& joint = model.joints[j];
    tinygltf::Node node;
    node.name = style.prefix + joint.name;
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
    if (style.limit_extras && (joint.has_limits || j == 0)) extras["limits_deg"] = limits_value(joint);
    if (!extras.empty()) node.extras = tinygltf::Value(extras);
    m.nodes.push_back(node);
  }

  // The mesh lives where the skeleton does: inside the armature, in its units.
  const Mat3 to_mesh = ra.transpose() / sa;
  const size_t v = model.skin.positions.size();
  std::vector<float> pos(3 * v), nrm(3 * v), wts(4 * v);
  std::vector<uint16_t> jnt(4 * v);
  std::vector<uint8_t> jnt8(4 * v);
  for (size_t i = 0; i < v; ++i) {
    const Vec3 q = to_mesh * model.skin.positions[i];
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
      jnt8[4 * i + k] = static_cast<uint8_t>(jnt[4 * i + k]);
      sum += wts[4 * i + k];
      if (wk > model.skin.weights[i][largest]) largest = k;
    }
    wts[4 * i + largest] += 1.f - sum;
  }
  // The smallest index and joint types that fit keep the committed assets small.
  std::vector<uint32_t> idx;
  for (const auto& t : model.skin.triangles) idx.insert(idx.end(), t.begin(), t.end());
  std::vector<uint16_t> idx16(idx.begin(), idx.end());
  const bool short_indices = v < 65535, byte_joints = n < 256;
  std::vector<float> ibm(16 * n);
  for (size_t j = 0; j < n; ++j) {
    Mat4 world_in_mesh = Mat4::Identity();  // the joint's frame relative to the mesh's space
    world_in_mesh.topLeftCorner<3, 3>() = to_mesh * w[j] * sa;
    world_in_mesh.topRightCorner<3, 1>() = to_mesh * p[j];
    const Mat4 inv = world_in_mesh.inverse();
    for (int k = 0; k < 16; ++k) ibm[16 * j + k] = static_cast<float>(inv.data()[k]);  // column-major both
  }

  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes["POSITION"] = append_float_accessor(m, append_view(m, pos.data(), pos.size() * 4), TINYGLTF_TYPE_VEC3, v, {}, {});
  prim.attributes["NORMAL"] = append_float_accessor(m, append_view(m, nrm.data(), nrm.size() * 4), TINYGLTF_TYPE_VEC3, v, {}, {});
  prim.attributes["JOINTS_0"] =
      byte_joints ? add_accessor(m, append_view(m, jnt8.data(), jnt8.size()), TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                 TINYGLTF_TYPE_VEC4, v)
                  : add_accessor(m, append_view(m, jnt.data(), jnt.size() * 2), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                 TINYGLTF_TYPE_VEC4, v);
  prim.attributes["WEIGHTS_0"] = append_float_accessor(m, append_view(m, wts.data(), wts.size() * 4), TINYGLTF_TYPE_VEC4, v, {}, {});
  prim.indices = short_indices ? add_accessor(m, append_view(m, idx16.data(), idx16.size() * 2),
                                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, idx.size())
                              : add_accessor(m, append_view(m, idx.data(), idx.size() * 4),
                                             TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, idx.size());
  for (const auto& [name, id] : prim.attributes) m.bufferViews[m.accessors[id].bufferView].target = TINYGLTF_TARGET_ARRAY_BUFFER;
  m.bufferViews[m.accessors[prim.indices].bufferView].target = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
  prim.material = 0;

  tinygltf::Material mat;
  mat.name = "Skin";
  mat.pbrMetallicRoughness.baseColorFactor = {model.base_color[0], model.base_color[1], model.base_color[2], model.base_color[3]};
  mat.pbrMetallicRoughness.metallicFactor = 0.0;
  mat.pbrMetallicRoughness.roughnessFactor = 0.7;
  m.materials.push_back(mat);

  tinygltf::Mesh mesh;
  mesh.name = model.name;
  mesh.primitives.push_back(prim);
  m.meshes.push_back(mesh);

  tinygltf::Skin skin;
  skin.name = model.name;
  for (size_t j = 0; j < n; ++j) skin.joints.push_back(first_joint_node + static_cast<int>(j));
  skin.skeleton = first_joint_node;
  skin.inverseBindMatrices = add_accessor(m, append_view(m, ibm.data(), ibm.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                          TINYGLTF_TYPE_MAT4, n);
  m.skins.push_back(skin);

  tinygltf::Node body;
  body.name = "Body";
  body.mesh = 0;
  body.skin = 0;
  m.nodes.push_back(body);
  const int body_node = static_cast<int>(m.nodes.size()) - 1;
  if (style.armature)
    m.nodes[0].children.push_back(body_node);  // Mixamo and Blender keep the mesh under the armature

  tinygltf::Scene scene;
  scene.name = "Scene";
  scene.nodes = {0};
  if (!style.armature) scene.nodes.push_back(body_node);
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  if (Status s = fill_position_bounds(m, path); !s.is_ok()) return s;
  clear_bind_matrix_targets(m);
  tinygltf::TinyGLTF writer;
  std::ostringstream bytes;
  const bool binary = ext == ".glb";
  if (!writer.WriteGltfSceneToStream(&m, bytes, /*prettyPrint=*/!binary, /*writeBinary=*/binary) || !bytes)
    return io_error(path + ": serialising glTF failed");
  return write_file_atomically(path, bytes.str());
}

}  // namespace untangle::io

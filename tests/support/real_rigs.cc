#include "support/real_rigs.h"

#include <gtest/gtest.h>

#include <map>

#include "mesh/default_character.h"
#include "mesh/skin_weights.h"
#include "rig/euler.h"
#include "rig/forward_kinematics.h"

namespace untangle::testing {

namespace {

struct Bone {
  std::string name, parent;
  Vec3 offset;
  double radius;  // of the capsule parent -> this joint (the surface is built from these)
};

// Mixamo's layout and names, at the bench rig's proportions.
std::vector<Bone> bones(const RealRigShape& shape) {
  std::vector<Bone> b = {{"Hips", "", Vec3(0, 1.0, 0), -1}};
  std::string chest;
  if (shape.mixamo_spine) {
    b.push_back({"Spine", "Hips", Vec3(0, 0.10, 0), 0.11});
    b.push_back({"Spine1", "Spine", Vec3(0, 0.12, 0), 0.12});
    b.push_back({"Spine2", "Spine1", Vec3(0, 0.14, 0), 0.12});
    chest = "Spine2";
    b.push_back({"Neck", chest, Vec3(0, 0.14, 0), 0.06});
  } else {
    b.push_back({"Spine", "Hips", Vec3(0, 0.10, 0), 0.11});
    b.push_back({"Spine1", "Spine", Vec3(0, 0.20, 0), 0.12});
    chest = "Spine1";
    b.push_back({"Neck", chest, Vec3(0, 0.20, 0), 0.06});
  }
  b.push_back({"Head", "Neck", Vec3(0, 0.10, 0), 0.05});
  const double head = shape.cartoon_head ? 0.2 : 0.1;
  b.push_back({"HeadTop_End", "Head", Vec3(0, 0.20, 0), head});
  for (const int side : {+1, -1}) {
    const std::string s = side > 0 ? "Left" : "Right";
    const double x = side;
    if (shape.mixamo_spine) {
      b.push_back({s + "Shoulder", chest, Vec3(0.06 * x, 0.11, 0), 0.05});
      b.push_back({s + "Arm", s + "Shoulder", Vec3(0.13 * x, 0.0, 0), 0.05});
    } else {
      b.push_back({s + "Arm", chest, Vec3(0.19 * x, 0.17, 0), 0.05});
    }
    b.push_back({s + "ForeArm", s + "Arm", Vec3(0.28 * x, 0, 0), 0.045});
    b.push_back({s + "Hand", s + "ForeArm", Vec3(0.26 * x, 0, 0), 0.04});
    if (shape.fingers) {
      const char* names[] = {"Thumb", "Index", "Middle", "Ring", "Pinky"};
      for (int f = 0; f < 5; ++f) {
        const std::string finger = s + "Hand" + names[f];
        // Knuckles across the palm's end; the thumb starts nearer the wrist, turned forward.
        const Vec3 base = f == 0 ? Vec3(0.03 * x, -0.01, 0.04) : Vec3(0.09 * x, 0, 0.033 - 0.022 * (f - 1));
        const Vec3 dir = f == 0 ? Vec3(0.7 * x, 0, 0.7).normalized() : Vec3(x, 0, 0);
        b.push_back({finger + "1", s + "Hand", base, 0.035});
        b.push_back({finger + "2", finger + "1", 0.045 * dir, 0.011});
        b.push_back({finger + "3", finger + "2", 0.035 * dir, 0.010});
        b.push_back({finger + "4", finger + "3", 0.028 * dir, 0.009});
      }
    } else {
      b.push_back({s + "HandEnd", s + "Hand", Vec3(0.17 * x, 0, 0), 0.035});
    }
    b.push_back({s + "UpLeg", "Hips", Vec3(0.1 * x, -0.05, 0), 0.07});
    b.push_back({s + "Leg", s + "UpLeg", Vec3(0, -0.43, 0), 0.07});
    b.push_back({s + "Foot", s + "Leg", Vec3(0, -0.42, 0), 0.055});
    b.push_back({s + "ToeBase", s + "Foot", Vec3(0, -0.06, 0.12), 0.045});
    b.push_back({s + "Toe_End", s + "ToeBase", Vec3(0, 0, 0.06), 0.04});
  }
  return b;
}

bool is_end_bone(const std::string& name) {
  return name == "HeadTop_End" || name.find("Toe_End") != std::string::npos || name.find("HandEnd") != std::string::npos ||
         (name.size() > 1 && name.back() == '4' && name.find("Hand") != std::string::npos);
}

}  // namespace

mesh::CharacterModel real_rig_model(const RealRigShape& shape) {
  const std::vector<Bone> spec = bones(shape);
  mesh::CharacterModel model;
  model.name = "RealRig";
  std::map<std::string, int> index;
  for (const Bone& b : spec) {
    rig::Joint j;
    j.name = b.name;
    j.parent = b.parent.empty() ? -1 : index.at(b.parent);
    j.offset = b.offset;
    j.radius = b.radius;
    index[b.name] = static_cast<int>(model.joints.size());
    model.joints.push_back(j);
  }
  std::vector<mesh::Capsule> capsules = mesh::rest_capsules(model.joints);
  // Fingers fused into a mitten at this voxel size still give the hand its shape.
  const mesh::SurfaceMesh surface = mesh::capsule_surface(capsules);
  mesh::skin_surface(surface, model);
  if (shape.end_bones) return model;

  // Without end bones: the same surface and weights (end bones carry no skin: the segment into
  // them is carried by their parent), on a skeleton that stops at the head, hands and toes.
  std::vector<int> remap(model.joints.size(), -1);
  std::vector<rig::Joint> kept;
  for (size_t j = 0; j < model.joints.size(); ++j) {
    if (is_end_bone(model.joints[j].name)) continue;
    rig::Joint joint = model.joints[j];
    joint.parent = joint.parent < 0 ? -1 : remap[joint.parent];
    remap[j] = static_cast<int>(kept.size());
    kept.push_back(joint);
  }
  for (size_t v = 0; v < model.skin.joints.size(); ++v)
    for (int k = 0; k < 4; ++k) {
      int j = model.skin.joints[v][k];
      while (remap[j] < 0) j = model.joints[j].parent;
      model.skin.joints[v][k] = remap[j];
    }
  model.joints = kept;
  return model;
}

namespace {
// What every exporter shares: no capsule or limit extras (real files carry none).
io::WriteStyle bare_style(const char* generator) {
  io::WriteStyle s;
  s.radius_extras = s.limit_extras = false;
  s.generator = generator;
  return s;
}
}  // namespace

mesh::CharacterModel fingered_rig_model() {
  RealRigShape shape;
  shape.fingers = true;
  return real_rig_model(shape);
}

io::WriteStyle blender_mixamo_style() {
  io::WriteStyle s = bare_style("Khronos glTF Blender I/O (shape only)");
  s.prefix = "mixamorig:";
  s.bone_aligned = true;
  s.armature = true;
  s.armature_scale = 0.01;
  s.armature_rotation = Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()));
  // The mesh object's own transform, written on its node (glTF's skinning ignores it).
  s.mesh_node_scale = 0.01;
  s.mesh_node_rotation = Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()));
  s.mesh_node_translation = Vec3(0.0, 0.0, 3.0);
  return s;
}

io::WriteStyle collada2gltf_style() {
  io::WriteStyle s = bare_style("COLLADA2GLTF (shape only)");
  s.bind_shape_scale = 0.01;  // positions in centimetres, the inverse binds scale them back
  return s;
}

io::WriteStyle ready_player_me_style() {
  io::WriteStyle s = bare_style("Ready Player Me (shape only)");
  s.armature = true;
  s.skin_count = 4;
  return s;
}

io::WriteStyle ik_rig_style() {
  io::WriteStyle s = bare_style("rig with IK and control bones (shape only)");
  s.bone_aligned = true;
  s.armature = true;
  s.control_root = "Root";
  s.helpers = {{"IK_Foot.L", "", Vec3(0.1, 0.05, 0.0)},    {"IK_Foot.R", "", Vec3(-0.1, 0.05, 0.0)},
               {"Pole_Knee.L", "", Vec3(0.1, 0.5, 0.5)},   {"Pole_Knee.R", "", Vec3(-0.1, 0.5, 0.5)},
               {"IK_Hand.L", "", Vec3(0.9, 1.45, 0.0)},    {"IK_Hand.R", "", Vec3(-0.9, 1.45, 0.0)},
               {"Socket_Weapon", "RightHand", Vec3(-0.8, 1.47, 0.03)}};
  return s;
}

io::WriteStyle unnamed_joints_style() {
  io::WriteStyle s = bare_style("THREE.GLTFExporter (shape only)");
  s.unnamed_joints = true;
  return s;
}

std::vector<ExporterStyle> exporter_styles() {
  return {{"blender_mixamo", blender_mixamo_style()},
          {"collada2gltf", collada2gltf_style()},
          {"ready_player_me", ready_player_me_style()},
          {"ik_rig", ik_rig_style()},
          {"unnamed", unnamed_joints_style()}};
}

VecX turn_bones(const rig::Skeleton& skeleton, const VecX& q, const std::vector<std::pair<std::string, Quat>>& turns) {
  VecX out = q;
  rig::JointFrames rest, now;
  rig::forward_kinematics(skeleton, rig::rest_pose(skeleton), rest);
  for (const auto& [name, turn] : turns) {
    int j = -1;
    for (int k = 0; k < skeleton.joint_count() && j < 0; ++k) {
      const std::string& n = skeleton.joint(k).name;
      if (n == name || (n.size() > name.size() && n[n.size() - name.size() - 1] == ':' &&
                        n.compare(n.size() - name.size(), name.size(), name) == 0))
        j = k;
    }
    EXPECT_GE(j, 0) << name;
    if (j < 0) continue;
    // Parents come first in `turns` order only if listed so; recompute the frames each time.
    rig::forward_kinematics(skeleton, out, now);
    const rig::Joint& joint = skeleton.joint(j);
    const Mat3 parent = joint.parent < 0 ? skeleton.root_frame().linear() : now.rotation[joint.parent];
    const Mat3 world = turn.toRotationMatrix() * rest.rotation[j];
    const Quat local(parent.transpose() * world);
    out.segment<3>(3 * j) = rig::coordinates_from_local_rotation(joint, local);
  }
  return out;
}

VecX hand_in_chest(const rig::Skeleton& skeleton, const VecX& q, const mesh::CharacterModel& model,
                   const io::WriteStyle& style) {
  const Vec3 d1 = Vec3(0, -0.3, 1).normalized();
  const Vec3 elbow = Vec3(0.19, 1.47, 0) + 0.28 * d1;
  const Vec3 d2 = (Vec3(0.02, 1.32, 0.02) - elbow).normalized();
  // Arm and forearm bones point along +x at rest (T-pose, left = +x).
  return turn_bones(skeleton, q, {{loaded_name(model, style, "LeftArm"), Quat::FromTwoVectors(Vec3::UnitX(), d1)},
                                  {loaded_name(model, style, "LeftForeArm"), Quat::FromTwoVectors(Vec3::UnitX(), d2)}});
}

VecX within_limits(const rig::Skeleton& skeleton, const VecX& q) {
  VecX out = q;
  for (int j = 1; j < skeleton.joint_count(); ++j) {
    const rig::Joint& joint = skeleton.joint(j);
    if (!joint.has_limits) continue;
    const Quat local = rig::local_rotation(joint, q.segment<3>(3 * j));
    const Quat relative = (joint.rest * joint.axes).conjugate() * local * joint.axes;
    double best = 1e9;
    for (const Vec3& e : rig::matrix_to_euler_pair(relative.toRotationMatrix())) {
      Vec3 c;
      for (int a = 0; a < 3; ++a) c[a] = std::clamp(e[a], joint.limits[a].lo, joint.limits[a].hi);
      const double off = rig::rotation_angle_between(local, rig::local_rotation(joint, c));
      if (off < best) best = off, out.segment<3>(3 * j) = c;
    }
  }
  return out;
}

int root_node_index(const io::WriteStyle& style) { return (style.armature ? 1 : 0) + (style.control_root.empty() ? 0 : 1); }

std::string loaded_name(const mesh::CharacterModel& model, const io::WriteStyle& style, const std::string& joint) {
  if (!style.unnamed_joints) return style.prefix + joint;
  const int first = root_node_index(style);
  for (size_t j = 0; j < model.joints.size(); ++j)
    if (model.joints[j].name == joint) return "node" + std::to_string(first + static_cast<int>(j));
  ADD_FAILURE() << "no joint " << joint;
  return joint;
}

std::string write_rig(const mesh::CharacterModel& model, const io::WriteStyle& style, const std::string& dir,
                      const std::string& name) {
  const std::string path = dir + "/" + name + ".glb";
  const Status s = io::save_character_model(model, path, style);
  EXPECT_TRUE(s.is_ok()) << s.message();
  return path;
}

}  // namespace untangle::testing

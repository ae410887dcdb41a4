// load_character on the bench files and on variants of the rig that exercise the reading rules.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <stdexcept>

#include "glb_edit.h"
#include "io/character.h"
#include "rig/euler.h"
#include "rig/forward_kinematics.h"

namespace untangle::io {
namespace {

using test::bench;
using test::GltfParts;

using test::load_ok;

// World positions of every joint by name, for comparing skeletons whose joint order may differ.
std::map<std::string, Vec3> positions_by_name(const rig::Skeleton& s, const VecX& q) {
  const std::vector<Vec3> p = rig::joint_positions(s, q);
  std::map<std::string, Vec3> out;
  for (int j = 0; j < s.joint_count(); ++j) out[s.joint(j).name] = p[j];
  return out;
}

TEST(LoadCharacter, BenchRig) {
  const Character rig = load_ok(bench("rig.glb"));
  const rig::Skeleton& s = rig.skeleton;
  ASSERT_EQ(s.joint_count(), 22);
  EXPECT_EQ(s.joint(0).name, "Hips");
  EXPECT_EQ(s.joint(0).parent, -1);
  EXPECT_EQ(rig.joint_nodes[0], 0);
  for (int j = 1; j < s.joint_count(); ++j) EXPECT_LT(s.joint(j).parent, j) << "topological order";
  // Radii and limits as written in the file.
  EXPECT_DOUBLE_EQ(s.joint(s.find("Spine")).radius, 0.11);
  EXPECT_DOUBLE_EQ(s.joint(s.find("LeftForeArm")).radius, 0.045);
  const rig::Joint& arm = s.joint(s.find("LeftArm"));
  EXPECT_TRUE(arm.has_limits);
  EXPECT_NEAR(arm.limits[1].lo, -130.0 * kDegToRad, 1e-12);
  EXPECT_NEAR(arm.limits[2].hi, 100.0 * kDegToRad, 1e-12);
  EXPECT_TRUE(s.joint(0).limits[0].locked());
  for (bool fitted : rig.radius_fitted) EXPECT_FALSE(fitted);
  // The rest pose: every coordinate zero, offsets in metres.
  ASSERT_EQ(rig.pose.size(), 66);
  EXPECT_LT(rig.pose.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(s.joint(s.find("LeftForeArm")).offset.isApprox(Vec3(0.28, 0, 0), 1e-12));
  const auto p = positions_by_name(s, rig.pose);
  EXPECT_NEAR(p.at("HeadEnd").y(), 1.0 + 0.1 + 0.2 + 0.2 + 0.1 + 0.2, 1e-9);
  // The skin: one primitive of the capsule body, weights normalised, joints in range. The file's
  // 2,100 vertices repeat 148 where capsules' seams meet (welded, mesh/skin_weld.h), and 96 of its
  // 3,780 triangles have no area (two of their corners are copies of one vertex).
  EXPECT_EQ(rig.skin.positions.size(), 2100u - 148u);
  EXPECT_EQ(rig.skin.triangles.size(), 11340u / 3 - 96u);
  for (size_t v = 0; v < rig.skin.weights.size(); ++v) {
    EXPECT_NEAR(rig.skin.weights[v].sum(), 1.0, 1e-6);
    for (int k = 0; k < 4; ++k) EXPECT_LT(rig.skin.joints[v][k], 22);
  }
  EXPECT_TRUE(rig.animations.empty());
}

TEST(LoadCharacter, BenchPoseMatchesOntoTheRig) {
  const Character rig = load_ok(bench("rig.glb"));
  const Character pose = load_ok(bench("unfold/pose_000.glb"));
  // Same joints, listed in another node order.
  bool node_order_differs = false;
  for (int j = 0; j < 22; ++j)
    node_order_differs = node_order_differs || rig.joint_nodes[rig.skeleton.find(pose.skeleton.joint(j).name)] != pose.joint_nodes[j];
  EXPECT_TRUE(node_order_differs);
  EXPECT_GT(pose.pose.cwiseAbs().maxCoeff(), 0.3);  // really a tangled pose
  auto q = match_pose(rig, pose);
  ASSERT_TRUE(q.is_ok()) << q.status().message();
  const auto on_rig = positions_by_name(rig.skeleton, *q);
  const auto in_file = positions_by_name(pose.skeleton, pose.pose);
  for (const auto& [name, x] : in_file) EXPECT_LT((on_rig.at(name) - x).norm(), 1e-9) << name;
  // And the pose is not the rest pose: the hands moved.
  const auto rest = positions_by_name(rig.skeleton, rig.pose);
  EXPECT_GT((rest.at("LeftHandEnd") - on_rig.at("LeftHandEnd")).norm(), 0.1);
}

TEST(LoadCharacter, MatchPoseRefusesAnotherSkeleton) {
  const test::TempDir tmp("match");
  const std::string& dir = tmp.path;
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  parts.json["nodes"][parts.node("LeftHand")]["name"] = "LeftPaw";
  parts.write_glb(dir + "/renamed.glb");
  const Character rig = load_ok(bench("rig.glb"));
  const Character other = load_ok(dir + "/renamed.glb");
  auto q = match_pose(rig, other);
  ASSERT_FALSE(q.is_ok());
  EXPECT_EQ(q.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(q.status().message().find("rig.glb"), std::string::npos);
  EXPECT_NE(q.status().message().find("renamed.glb"), std::string::npos);
  EXPECT_NE(q.status().message().find("LeftHand"), std::string::npos);
}

TEST(LoadCharacter, GltfWithExternalOrEmbeddedBufferReadsLikeTheGlb) {
  const test::TempDir tmp("formats");
  const std::string& dir = tmp.path;
  const GltfParts parts = GltfParts::read_glb(bench("unfold/pose_004.glb"));
  parts.write_gltf_external(dir + "/external.gltf", "external.bin");
  parts.write_gltf_embedded(dir + "/embedded.gltf");
  const Character glb = load_ok(bench("unfold/pose_004.glb"));
  for (const char* name : {"/external.gltf", "/embedded.gltf"}) {
    const Character gltf = load_ok(dir + name);
    EXPECT_EQ(gltf.skeleton.joint_count(), 22);
    EXPECT_LT((gltf.pose - glb.pose).cwiseAbs().maxCoeff(), 1e-12) << name;
    EXPECT_EQ(gltf.skin.positions.size(), glb.skin.positions.size());
  }
}

TEST(LoadCharacter, FoldsScaledAncestorsIntoTheRootFrame) {
  // Mixamo style: an "Armature" node above the root, turned 90 degrees about x and scaled 0.01,
  // with joint translations in centimetres.
  const test::TempDir tmp("fold");
  const std::string& dir = tmp.path;
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  auto& nodes = parts.json["nodes"];
  for (auto& n : nodes)
    if (n.contains("translation") && n.value("name", "") != "Body")
      for (auto& t : n["translation"]) t = t.get<double>() * 100.0;
  const double h = std::sqrt(0.5);
  nodes.push_back({{"name", "Armature"}, {"children", {0}}, {"rotation", {h, 0.0, 0.0, h}}, {"scale", {0.01, 0.01, 0.01}},
                   {"translation", {0.5, 0.0, 0.0}}});
  parts.json["scenes"][0]["nodes"] = {static_cast<int>(nodes.size()) - 1, 22};
  // The joints' units are now centimetres: so are the inverse bind matrices' (glTF's rule puts a
  // vertex at joint world * inverse bind * position, and the mesh has not changed).
  Mat4 to_cm = Mat4::Identity();
  to_cm.topLeftCorner<3, 3>() *= 100.0;
  parts.premultiply_inverse_binds(0, to_cm);
  parts.write_glb(dir + "/mixamo.glb");
  const Character rig = load_ok(bench("rig.glb"));
  const Character folded = load_ok(dir + "/mixamo.glb");
  ASSERT_EQ(folded.skeleton.joint_count(), 22);
  EXPECT_FALSE(folded.notes.empty());
  for (int j = 0; j < 22; ++j)
    EXPECT_TRUE(folded.skeleton.joint(j).offset.isApprox(rig.skeleton.joint(j).offset, 1e-9)) << folded.skeleton.joint(j).name;
  const Mat3 rx = Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()).toRotationMatrix();
  EXPECT_TRUE(folded.skeleton.root_frame().linear().isApprox(rx, 1e-9));
  const auto a = positions_by_name(rig.skeleton, rig.pose);
  const auto b = positions_by_name(folded.skeleton, folded.pose);
  for (const auto& [name, x] : a) EXPECT_LT((Vec3(0.5, 0, 0) + rx * x - b.at(name)).norm(), 1e-9) << name;
}

TEST(LoadCharacter, JointMatrixIsDecomposed) {
  const test::TempDir tmp("matrix");
  const std::string& dir = tmp.path;
  GltfParts parts = GltfParts::read_glb(bench("unfold/pose_002.glb"));
  auto& spine = parts.json["nodes"][parts.node("Spine")];
  const auto& r = spine["rotation"];
  const Quat q(r[3].get<double>(), r[0].get<double>(), r[1].get<double>(), r[2].get<double>());
  Mat4 m = Mat4::Identity();
  m.topLeftCorner<3, 3>() = q.normalized().toRotationMatrix();
  m.topRightCorner<3, 1>() = Vec3(spine["translation"][0].get<double>(), spine["translation"][1].get<double>(),
                                  spine["translation"][2].get<double>());
  spine.erase("rotation");
  spine.erase("translation");
  spine["matrix"] = std::vector<double>(m.data(), m.data() + 16);
  parts.write_glb(dir + "/matrix.glb");
  const Character trs = load_ok(bench("unfold/pose_002.glb"));
  const Character mat = load_ok(dir + "/matrix.glb");
  EXPECT_LT((trs.pose - mat.pose).cwiseAbs().maxCoeff(), 1e-9);
  const int s = mat.skeleton.find("Spine");
  EXPECT_TRUE(mat.skeleton.joint(s).offset.isApprox(trs.skeleton.joint(s).offset, 1e-12));
}

TEST(LoadCharacter, MissingRadiiAreFittedFromTheSkin) {
  const test::TempDir tmp("fit");
  const std::string& dir = tmp.path;
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  for (const char* name : {"LeftForeArm", "LeftLeg", "Neck", "Chest"}) parts.json["nodes"][parts.node(name)]["extras"].erase("radius");
  parts.write_glb(dir + "/no_radius.glb");
  const Character c = load_ok(dir + "/no_radius.glb");
  const rig::Skeleton& s = c.skeleton;
  // The rig's body is made of capsules of the file's radii, so fitting must find them again.
  for (const auto& [name, radius] : std::vector<std::pair<std::string, double>>{{"LeftForeArm", 0.045}, {"LeftLeg", 0.07}, {"Neck", 0.06}}) {
    const int j = s.find(name);
    EXPECT_TRUE(c.radius_fitted[j]) << name;
    EXPECT_NEAR(s.joint(j).radius, radius, 0.15 * radius) << name;
  }
  // Spine -> Chest is 0.2 m long and its capsule 0.12 m thick: a torso is wider than its spine
  // segments are long, and the fit follows it (no clamp to half the length).
  const int chest = s.find("Chest");
  EXPECT_TRUE(c.radius_fitted[chest]);
  EXPECT_NEAR(s.joint(chest).radius, 0.12, 0.15 * 0.12);
  EXPECT_FALSE(c.radius_fitted[s.find("Spine")]);
  EXPECT_DOUBLE_EQ(s.joint(s.find("Spine")).radius, 0.11);
  bool noted = false;
  for (const std::string& n : c.notes)
    noted = noted || (n.find("fitted") != std::string::npos && n.find("LeftForeArm") != std::string::npos);
  EXPECT_TRUE(noted);
  // A file that gives capsule radii states its capsules: no tips are added to them.
  for (int j = 0; j < s.joint_count(); ++j) EXPECT_LT(s.joint(j).tip_radius, 0.0) << s.joint(j).name;
}

// The solving commands load no skin mesh (LoadParts): the same character either way, and the skin
// still comes when capsules are fitted from it.
TEST(LoadCharacter, CapsulesOnlyLoadGivesTheSameCharacterWithoutTheSkin) {
  const test::TempDir tmp("parts");
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  parts.json["nodes"][parts.node("LeftForeArm")]["extras"].erase("radius");
  parts.write_glb(tmp.path + "/one_fitted.glb");
  for (const std::string path : {bench("pairs/pose_006.glb"), tmp.path + "/one_fitted.glb"}) {
    const Character full = load_ok(path);
    auto light = load_character(path, {}, {}, kCapsulesOnly);
    ASSERT_TRUE(light.is_ok()) << light.status().message();
    const rig::Skeleton &a = full.skeleton, &b = light->skeleton;
    ASSERT_EQ(a.joint_count(), b.joint_count()) << path;
    for (int j = 0; j < a.joint_count(); ++j) {
      EXPECT_EQ(a.joint(j).name, b.joint(j).name);
      EXPECT_EQ(a.joint(j).radius, b.joint(j).radius) << path << " " << a.joint(j).name;
      EXPECT_EQ(a.joint(j).tip_radius, b.joint(j).tip_radius) << path << " " << a.joint(j).name;
      EXPECT_EQ(a.joint(j).offset, b.joint(j).offset);
    }
    EXPECT_EQ(full.pose, light->pose);
    EXPECT_EQ(full.notes, light->notes) << path;
    EXPECT_EQ(full.radius_fitted, light->radius_fitted);
    EXPECT_FALSE(full.skin.positions.empty());
    const bool fitted = path != bench("pairs/pose_006.glb");
    EXPECT_EQ(light->skin.positions.size(), fitted ? full.skin.positions.size() : 0u) << path;
  }
}

// Blender and Mixamo split a body over several meshes and primitives sharing one skin: all of them
// make up the skin, each primitive's triangles index its own vertices, and fitting sees all.
TEST(LoadCharacter, SeveralMeshesAndPrimitivesShareTheSkin) {
  const test::TempDir tmp("primitives");
  GltfParts one = GltfParts::read_glb(bench("rig.glb"));
  for (const char* name : {"LeftForeArm", "LeftLeg"}) one.json["nodes"][one.node(name)]["extras"].erase("radius");
  GltfParts split = one;
  // A second primitive in the same mesh, and a second mesh node with the same skin.
  auto& primitives = split.json["meshes"][0]["primitives"];
  primitives.push_back(primitives[0]);
  split.json["meshes"].push_back(split.json["meshes"][0]);
  split.json["meshes"][1]["name"] = "Body2";
  nlohmann::json node = split.json["nodes"][split.node("Body")];
  node["name"] = "Body2";
  node["mesh"] = 1;
  split.json["nodes"].push_back(node);
  split.json["scenes"][0]["nodes"].push_back(static_cast<int>(split.json["nodes"].size()) - 1);
  one.write_glb(tmp.path + "/one.glb");
  split.write_glb(tmp.path + "/split.glb");
  const Character a = load_ok(tmp.path + "/one.glb");
  const Character b = load_ok(tmp.path + "/split.glb");
  // Every primitive is read; the copies' vertices are the first's (welded), so each copy's
  // triangles name the first copy's vertices.
  ASSERT_EQ(b.skin.positions.size(), a.skin.positions.size());
  ASSERT_EQ(b.skin.triangles.size(), 4 * a.skin.triangles.size());
  for (size_t t = 0; t < b.skin.triangles.size(); ++t) EXPECT_EQ(b.skin.triangles[t], a.skin.triangles[t % a.skin.triangles.size()]);
  // Duplicated vertices leave the fitted radii where they were.
  for (const char* name : {"LeftForeArm", "LeftLeg"}) {
    const int j = a.skeleton.find(name);
    EXPECT_TRUE(b.radius_fitted[j]);
    EXPECT_NEAR(b.skeleton.joint(j).radius, a.skeleton.joint(j).radius, 1e-6) << name;
  }
}

// World matrix of every node from the JSON's TRS (the test rig has no matrices).
std::vector<Mat4> world_from_json(const nlohmann::json& nodes) {
  std::vector<int> parent(nodes.size(), -1);
  for (size_t p = 0; p < nodes.size(); ++p)
    for (const auto& c : nodes[p].value("children", nlohmann::json::array())) parent[c.get<int>()] = static_cast<int>(p);
  std::vector<Mat4> world(nodes.size());
  std::function<Mat4(int)> get = [&](int n) -> Mat4 {
    Mat4 local = Mat4::Identity();
    const auto& node = nodes[n];
    if (node.contains("rotation")) {
      const auto& r = node["rotation"];
      local.topLeftCorner<3, 3>() = Quat(r[3].get<double>(), r[0].get<double>(), r[1].get<double>(), r[2].get<double>()).toRotationMatrix();
    }
    if (node.contains("translation"))
      for (int k = 0; k < 3; ++k) local(k, 3) = node["translation"][k].get<double>();
    return parent[n] < 0 ? local : Mat4(get(parent[n]) * local);
  };
  for (size_t n = 0; n < nodes.size(); ++n) world[n] = get(static_cast<int>(n));
  return world;
}

TEST(LoadCharacter, RestRotationsComeFromTheBindMatrices) {
  // Bind the rig with LeftArm turned by R0 (as exporters do for bones that do not point along an
  // axis): its rest rotation is R0, so the bind pose is q = 0, and a node rotation of R0 * Rz(0.3)
  // reads as z = 0.3 on LeftArm.
  const test::TempDir tmp("bind");
  const std::string& dir = tmp.path;
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  const int arm = parts.node("LeftArm");
  const Quat r0(Eigen::AngleAxisd(0.8, Vec3(1, -2, 0.5).normalized()));
  parts.json["nodes"][arm]["rotation"] = {r0.x(), r0.y(), r0.z(), r0.w()};
  // The forearm's node rotation undoes R0, so the bind pose of the arm chain is still the T-pose.
  const Quat back = r0.conjugate();
  parts.json["nodes"][parts.node("LeftForeArm")]["rotation"] = {back.x(), back.y(), back.z(), back.w()};
  const std::vector<Mat4> world = world_from_json(parts.json["nodes"]);
  const auto& joints = parts.json["skins"][0]["joints"];
  const auto& ibm = parts.json["accessors"][5];
  const size_t at = parts.json["bufferViews"][ibm["bufferView"].get<int>()].value("byteOffset", size_t(0));
  for (size_t k = 0; k < joints.size(); ++k) {
    const Eigen::Matrix4f inv = world[joints[k].get<int>()].inverse().cast<float>();
    std::memcpy(parts.bin.data() + at + 64 * k, inv.data(), 64);
  }
  parts.write_glb(dir + "/bind.glb");
  const Character bound = load_ok(dir + "/bind.glb");
  const rig::Skeleton& s = bound.skeleton;
  EXPECT_LT(rig::rotation_angle_between(s.joint(s.find("LeftArm")).rest, r0), 1e-6);
  EXPECT_LT(rig::rotation_angle_between(s.joint(s.find("LeftForeArm")).rest, back), 1e-6);
  EXPECT_LT(bound.pose.cwiseAbs().maxCoeff(), 1e-6);

  const Quat posed = r0 * Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  parts.json["nodes"][arm]["rotation"] = {posed.x(), posed.y(), posed.z(), posed.w()};
  parts.write_glb(dir + "/posed.glb");
  const Character p = load_ok(dir + "/posed.glb");
  const int j = p.skeleton.find("LeftArm");
  EXPECT_TRUE(p.pose.segment<3>(3 * j).isApprox(Vec3(0, 0, 0.3), 1e-6)) << p.pose.segment<3>(3 * j).transpose();
  // Through match_pose onto the plain rig (identity rests) the world positions agree.
  const Character rig = load_ok(bench("rig.glb"));
  auto q = match_pose(rig, p);
  ASSERT_TRUE(q.is_ok()) << q.status().message();
  const auto a = positions_by_name(rig.skeleton, *q), b = positions_by_name(p.skeleton, p.pose);
  for (const auto& [name, x] : b) EXPECT_LT((a.at(name) - x).norm(), 1e-9) << name;
}

TEST(LoadCharacter, ReadsStridedVertexData) {
  // POSITION interleaved with 4 bytes of padding per vertex (byteStride 16).
  const test::TempDir tmp("stride");
  const std::string& dir = tmp.path;
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  const auto& view = parts.json["bufferViews"][0];
  const size_t offset = view.value("byteOffset", size_t(0)), count = parts.json["accessors"][0]["count"].get<size_t>();
  std::vector<uint8_t> strided(16 * count, 0xAB);
  for (size_t v = 0; v < count; ++v) std::memcpy(strided.data() + 16 * v, parts.bin.data() + offset + 12 * v, 12);
  while (parts.bin.size() % 4) parts.bin.push_back(0);
  parts.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", parts.bin.size()}, {"byteLength", strided.size()},
                                       {"byteStride", 16}, {"target", 34962}});
  parts.bin.insert(parts.bin.end(), strided.begin(), strided.end());
  parts.json["accessors"][0]["bufferView"] = parts.json["bufferViews"].size() - 1;
  parts.write_glb(dir + "/strided.glb");
  const Character plain = load_ok(bench("rig.glb"));
  const Character c = load_ok(dir + "/strided.glb");
  ASSERT_EQ(c.skin.positions.size(), plain.skin.positions.size());
  for (size_t v = 0; v < c.skin.positions.size(); v += 97) EXPECT_EQ(c.skin.positions[v], plain.skin.positions[v]) << v;
}

}  // namespace
}  // namespace untangle::io

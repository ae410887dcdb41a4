// assets/character.glb is what make_default_character builds: regenerated here and compared
// (same joints, same capsules, mesh within tolerance), checked as a skinned surface, and run
// through the Khronos validator.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "io/character.h"
#include "io/character_write.h"
#include "mesh/default_character.h"
#include "rig/body.h"
#include "support/validator_run.h"

namespace untangle {
namespace {

namespace fs = std::filesystem;

const std::string kAsset = std::string(UNTANGLE_SOURCE_DIR) + "/assets/character.glb";

std::string temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("untangle_assets_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

io::Character load(const std::string& path) {
  auto c = io::load_character(path);
  EXPECT_TRUE(c.is_ok()) << c.status().message();
  if (!c.is_ok()) throw std::runtime_error(c.status().message());
  return std::move(*c);
}

TEST(DefaultCharacter, RegeneratedMatchesTheCommittedAsset) {
  const std::string fresh = temp_file("character.glb");
  ASSERT_TRUE(io::save_character_model(mesh::make_default_character(), fresh).is_ok());
  const io::Character a = load(kAsset), b = load(fresh);
  ASSERT_EQ(a.skeleton.joint_count(), b.skeleton.joint_count());
  for (int j = 0; j < a.skeleton.joint_count(); ++j) {
    const rig::Joint &ja = a.skeleton.joint(j), &jb = b.skeleton.joint(j);
    EXPECT_EQ(ja.name, jb.name);
    EXPECT_EQ(ja.parent, jb.parent);
    EXPECT_LT((ja.offset - jb.offset).norm(), 1e-9) << ja.name;
    EXPECT_DOUBLE_EQ(ja.radius, jb.radius) << ja.name;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(ja.limits[k].lo, jb.limits[k].lo, 1e-9) << ja.name;
      EXPECT_NEAR(ja.limits[k].hi, jb.limits[k].hi, 1e-9) << ja.name;
    }
  }
  const rig::Body ba = rig::build_body(a.skeleton), bb = rig::build_body(b.skeleton);
  ASSERT_EQ(ba.segments.size(), bb.segments.size());
  EXPECT_EQ(ba.pairs.size(), bb.pairs.size());
  for (size_t s = 0; s < ba.segments.size(); ++s) EXPECT_EQ(ba.segments[s].radius, bb.segments[s].radius);
  // The mesh: same size, every vertex within 0.1 mm (VTK and OpenMesh are deterministic; the
  // tolerance only absorbs float output).
  ASSERT_EQ(a.skin.positions.size(), b.skin.positions.size());
  ASSERT_EQ(a.skin.triangles.size(), b.skin.triangles.size());
  double worst = 0.0;
  for (size_t v = 0; v < a.skin.positions.size(); ++v)
    worst = std::max(worst, (a.skin.positions[v] - b.skin.positions[v]).norm());
  EXPECT_LT(worst, 1e-4);
  fs::remove_all(fs::path(fresh).parent_path());
}

TEST(DefaultCharacter, IsAHumanoidWithLimitsAndTheBenchLayout) {
  const io::Character c = load(kAsset);
  EXPECT_EQ(c.skeleton.joint_count(), 22);
  EXPECT_EQ(c.skeleton.joint(0).name, "Hips");
  for (const char* name : {"LeftArm", "LeftForeArm", "LeftHand", "RightUpLeg", "RightLeg", "RightFoot", "Head"})
    EXPECT_GE(c.skeleton.find(name), 0) << name;
  for (const rig::Joint& j : c.skeleton.joints()) EXPECT_TRUE(j.has_limits) << j.name;
  for (const bool fitted : c.radius_fitted) EXPECT_FALSE(fitted);  // every radius comes from extras
  const rig::Body body = rig::build_body(c.skeleton);
  EXPECT_EQ(body.segments.size(), 21u);
  EXPECT_EQ(body.pairs.size(), 177u);  // as ../shared/bench/rig.glb
}

TEST(DefaultCharacter, SkinIsAClosedOutwardSurfaceWithValidWeights) {
  const io::Character c = load(kAsset);
  const rig::SkinMesh& skin = c.skin;
  EXPECT_GT(skin.triangles.size(), 2000u);
  EXPECT_LT(skin.triangles.size(), 8000u);
  // Closed and manifold: every edge is shared by exactly two triangles, once each way.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : skin.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  int open = 0;
  for (const auto& [edge, count] : directed)
    if (count != 1 || directed.count({edge.second, edge.first}) == 0) ++open;
  EXPECT_EQ(open, 0);
  // Outward: positive enclosed volume, close to the capsules' (blends add a little).
  double volume = 0.0;
  for (const auto& t : skin.triangles)
    volume += skin.positions[t[0]].dot(skin.positions[t[1]].cross(skin.positions[t[2]])) / 6.0;
  EXPECT_GT(volume, 0.04);
  EXPECT_LT(volume, 0.12);
  std::vector<int> per_joint(c.skeleton.joint_count(), 0);
  for (size_t v = 0; v < skin.positions.size(); ++v) {
    EXPECT_NEAR(skin.weights[v].sum(), 1.0, 1e-5);
    EXPECT_GT(skin.weights[v].maxCoeff(), 0.0);
    for (int k = 0; k < 4; ++k)
      if (skin.weights[v][k] > 0.5) ++per_joint[skin.joints[v][k]];
  }
  // Every limb link owns some surface (the neck's capsule lies inside the chest's and head's).
  for (const char* name : {"Hips", "Spine", "Chest", "Head", "LeftArm", "LeftForeArm", "LeftHand", "RightArm",
                           "RightForeArm", "RightHand", "LeftUpLeg", "LeftLeg", "LeftFoot", "RightUpLeg", "RightLeg",
                           "RightFoot"})
    EXPECT_GT(per_joint[c.skeleton.find(name)], 0) << name;
}

TEST(DefaultCharacter, PassesTheKhronosValidator) {
  if (!test::validator_ready()) GTEST_SKIP() << "node or gltf-validator missing: run third_party/install-deps.sh";
  const std::string report = test::validator_report(kAsset);
  EXPECT_NE(report.find(" 0 errors, 0 warnings"), std::string::npos) << report;
}

}  // namespace
}  // namespace untangle

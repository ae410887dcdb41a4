// What Untangle writes passes the Khronos glTF validator (tests/tools/validate.mjs) with no error.
// Skipped, not failed, on machines without node or without the validator module
// (third_party/install-deps.sh installs it).
#include <gtest/gtest.h>

#include <filesystem>

#include "glb_edit.h"
#include "io/character.h"
#include "support/validator_run.h"

namespace untangle::io {
namespace {

namespace fs = std::filesystem;

class Validator : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::validator_ready()) GTEST_SKIP() << "node or gltf-validator missing: run third_party/install-deps.sh";
    dir_ = test::make_temp_dir("validate");
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  void expect_valid(const std::string& file) {
    const std::string log = test::validator_report(file);
    EXPECT_NE(log.find(" 0 errors"), std::string::npos) << log;
  }

  std::string dir_;
};

TEST_F(Validator, PoseAndMotionFilesHaveNoErrors) {
  auto rig = load_character(test::bench("rig.glb"));
  ASSERT_TRUE(rig.is_ok()) << rig.status().message();
  auto a = load_character(test::bench("pairs/pose_000.glb"));
  auto b = load_character(test::bench("pairs/pose_001.glb"));
  ASSERT_TRUE(a.is_ok() && b.is_ok());
  const VecX qa = *match_pose(*rig, *a), qb = *match_pose(*rig, *b);
  rig::Motion motion;
  motion.fps = 30.0;
  for (int k = 0; k <= 20; ++k) motion.frames.push_back(qa + (qb - qa) * (k / 20.0));
  for (const char* ext : {".glb", ".gltf"}) {
    const std::string pose = dir_ + "/pose" + ext, anim = dir_ + "/motion" + ext;
    ASSERT_TRUE(save_pose(*a, a->pose, pose).is_ok());
    ASSERT_TRUE(save_motion(*rig, motion, "untangled", anim).is_ok());
    expect_valid(pose);
    expect_valid(anim);
  }
}

// The file's own animation is kept beside the new one (gltf_write_test.cc): the result is still
// valid glTF, for a motion and for a pose.
TEST_F(Validator, FilesKeepingTheirOwnAnimationHaveNoErrors) {
  test::GltfParts parts = test::GltfParts::read_glb(test::bench("rig.glb"));
  parts.add_rotation_animation("wave", {0.0f, 1.0f}, {{parts.node("LeftArm"), {0, 0, 0, 1, 0, 0, 0.38268343f, 0.92387953f}}});
  parts.write_glb(dir_ + "/own.glb");
  auto own = load_character(dir_ + "/own.glb");
  ASSERT_TRUE(own.is_ok()) << own.status().message();
  ASSERT_EQ(own->animations.size(), 1u);
  rig::Motion motion;
  motion.fps = 30.0;
  for (int k = 0; k <= 10; ++k) motion.frames.push_back(own->pose * (k / 10.0));
  for (const char* ext : {".glb", ".gltf"}) {
    const std::string pose = dir_ + "/pose" + ext, anim = dir_ + "/motion" + ext;
    ASSERT_TRUE(save_pose(*own, own->pose, pose).is_ok());
    ASSERT_TRUE(save_motion(*own, motion, "wave", anim).is_ok());
    ASSERT_EQ(load_character(anim)->animations.size(), 2u);
    expect_valid(pose);
    expect_valid(anim);
  }
}

// A skin's skeleton root must lie above all its joints; readers take it as advice, so the character
// loads, and what is written from it names the joints' closest common root instead, where the
// input's would fail the validator (SKIN_SKELETON_INVALID).
TEST_F(Validator, ASkeletonRootBelowItsJointsIsWrittenAsTheirCommonRoot) {
  test::GltfParts parts = test::GltfParts::read_glb(test::bench("rig.glb"));
  const int hips = parts.node("Hips"), leg = parts.node("LeftLeg"), foot = parts.node("LeftFoot");
  parts.json["skins"][0]["skeleton"] = foot;
  // A second skin, used by no mesh, whose joints' common root is the knee, not the hips.
  parts.json["skins"].push_back({{"joints", {foot, leg}}, {"skeleton", foot}});
  parts.write_glb(dir_ + "/roots.glb");
  const Character c = test::load_ok(dir_ + "/roots.glb");
  int noted = 0;
  for (const std::string& n : c.notes)
    noted += n.find("as its skeleton root, which is not above its joint") != std::string::npos;
  EXPECT_EQ(noted, 2);
  const std::string out = dir_ + "/pose.glb";
  ASSERT_TRUE(save_pose(c, c.pose, out).is_ok());
  const test::GltfParts written = test::GltfParts::read_glb(out);
  EXPECT_EQ(written.json["skins"][0]["skeleton"], hips);
  EXPECT_EQ(written.json["skins"][1]["skeleton"], leg);
  expect_valid(out);
}

// glTF allows a node, a scene or a texture with no member; tinygltf wrote each as null, which no
// reader takes (the written motion did not load). They are written as {} again.
TEST_F(Validator, EmptyObjectsOfTheInputStayObjectsInTheOutput) {
  const std::pair<const char*, nlohmann::json> empties[] = {{"nodes", nlohmann::json::object()},
                                                            {"scenes", nlohmann::json::object()},
                                                            {"scenes", {{"nodes", nlohmann::json::array()}}},
                                                            {"textures", nlohmann::json::object()}};
  for (const auto& [member, empty] : empties) {
    test::GltfParts parts = test::GltfParts::read_glb(test::bench("rig.glb"));
    parts.json[member].push_back(empty);
    parts.write_glb(dir_ + "/empty.glb");
    const Character c = test::load_ok(dir_ + "/empty.glb");
    rig::Motion motion;
    motion.fps = 30.0;
    motion.frames = {c.pose, c.pose};
    for (const char* ext : {".glb", ".gltf"}) {
      const std::string out = dir_ + "/motion" + ext;
      ASSERT_TRUE(save_motion(c, motion, "still", out).is_ok()) << member;
      const Character back = test::load_ok(out);
      EXPECT_EQ(back.animations.size(), 1u) << member << ext;
      expect_valid(out);
    }
  }
}

TEST_F(Validator, CatchesABrokenFile) {
  // The check itself must be able to fail: an animation-time accessor without min/max is an error.
  test::GltfParts parts = test::GltfParts::read_glb(test::bench("rig.glb"));
  const int t = parts.add_float_accessor({0.f, 1.f}, "SCALAR", false);
  const int r = parts.add_float_accessor({0, 0, 0, 1, 0, 0, 0, 1}, "VEC4");
  parts.json["animations"] = {{{"samplers", {{{"input", t}, {"output", r}}}},
                               {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "rotation"}}}}}}}};
  parts.write_glb(dir_ + "/broken.glb");
  std::string log;
  EXPECT_EQ(test::run_validator(dir_ + "/broken.glb", log), 1) << log;
}

}  // namespace
}  // namespace untangle::io

// assets/poses/: at least ten tangled poses of the default character. Each is intersection-free,
// and the straight per-joint slerp from it back to the rest pose penetrates (otherwise it would
// not be tangled). Unfolding them runs in tests/cli/pose_library_cli_test.cc.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/character.h"
#include "rig/body.h"
#include "rig/motion.h"
#include "solver/certify.h"
#include "solver/energy.h"

namespace untangle {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> pose_files() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(std::string(UNTANGLE_SOURCE_DIR) + "/assets/poses"))
    if (e.path().extension() == ".glb") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(PoseLibrary, HasTenPosesOfTheDefaultCharacter) {
  const auto files = pose_files();
  EXPECT_GE(files.size(), 10u);
  auto rig = io::load_character(std::string(UNTANGLE_SOURCE_DIR) + "/assets/character.glb");
  ASSERT_TRUE(rig.is_ok()) << rig.status().message();
  for (const std::string& f : files) {
    auto pose = io::load_character(f);
    ASSERT_TRUE(pose.is_ok()) << pose.status().message();
    EXPECT_TRUE(io::match_pose(*rig, *pose).is_ok()) << f;  // same skeleton
  }
}

TEST(PoseLibrary, HasTheKindsTheIssueNames) {
  // Issue 4's kinds, each by the name poses.txt gives it (the rest of the checks apply to all).
  for (const char* name : {"legs_crossed", "ankles_crossed", "hands_behind_back", "hug_knee", "hug_knees", "lotus",
                           "eagle", "arms_folded", "arm_through_legs"})
    EXPECT_TRUE(fs::exists(std::string(UNTANGLE_SOURCE_DIR) + "/assets/poses/" + name + ".glb")) << name;
}

TEST(PoseLibrary, EveryPoseIsClearAndTangled) {
  for (const std::string& f : pose_files()) {
    auto c = io::load_character(f);
    ASSERT_TRUE(c.is_ok()) << c.status().message();
    const rig::Body body = rig::build_body(c->skeleton);
    const double clearance = solver::RepulsiveEnergy(c->skeleton, body).evaluate(c->pose).min_clearance;
    EXPECT_GT(clearance, 0.003) << f;
    rig::Motion motion;
    motion.fps = 1.0;
    motion.frames = {c->pose, rig::rest_pose(c->skeleton)};
    const solver::MotionCheck check =
        solver::check_keyed_motion(c->skeleton, body, rig::keyed_from_motion(c->skeleton, motion));
    EXPECT_FALSE(check.intersection_free) << f << ": the slerp to the rest pose is clear, so the pose is not tangled";
  }
}

}  // namespace
}  // namespace untangle

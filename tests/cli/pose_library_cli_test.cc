// The generating subcommands end to end: make-character and make-poses reproduce the committed
// assets, and unfold untangles every pose of the library (its motion passes verify).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "cli/cli_runner.h"
#include "io/character.h"
#include "io/glb_edit.h"
#include "rig/body.h"

namespace untangle::test {
namespace {

namespace fs = std::filesystem;

const std::string kAssets = std::string(UNTANGLE_SOURCE_DIR) + "/assets";

std::vector<std::string> pose_names() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kAssets + "/poses"))
    if (e.path().extension() == ".glb") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(PoseLibraryCli, UnfoldUntanglesEveryPose) {
  TempDir dir("pose_unfold");
  const auto names = pose_names();
  ASSERT_GE(names.size(), 10u);
  for (const std::string& name : names) {
    const std::string out = dir.path + "/" + name + ".glb";
    const CliRun unfold = run_cli("unfold '" + kAssets + "/poses/" + name + ".glb' -o '" + out + "' --json");
    EXPECT_EQ(unfold.exit_code, 0) << name << ": " << unfold.out << unfold.err;
    const CliRun verify = run_cli("verify '" + out + "' --json");
    EXPECT_EQ(verify.exit_code, 0) << name << ": " << verify.out << verify.err;
  }
}

TEST(PoseLibraryCli, MakePosesReproducesTheLibrary) {
  TempDir dir("pose_make");
  const CliRun run = run_cli("make-poses '" + kAssets + "/character.glb' '" + kAssets + "/poses/poses.txt' -o '" +
                             dir.path + "' --json");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  for (const std::string& name : pose_names()) {
    const io::Character fresh = load_ok(dir.path + "/" + name + ".glb");
    const io::Character kept = load_ok(kAssets + "/poses/" + name + ".glb");
    EXPECT_LT((fresh.pose - kept.pose).cwiseAbs().maxCoeff(), 1e-5) << name;
  }
}

TEST(PoseLibraryCli, MakeCharacterWritesALoadableCharacter) {
  TempDir dir("make_character");
  const CliRun run = run_cli("make-character -o '" + dir.path + "/c.glb' --json");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_EQ(run.summary["joints"], 22);
  const io::Character c = load_ok(dir.path + "/c.glb");
  EXPECT_EQ(c.skin.triangles.size(), static_cast<size_t>(run.summary["triangles"].get<int>()));
  const CliRun bad = run_cli("make-character");
  EXPECT_EQ(bad.exit_code, 2);
}

// A finger's first joint moves at least this many vertices by at least this weight (the generated
// mitten gives each 13-44 at weights up to 0.2-0.3; the hand's own weight rules the palm).
constexpr double kFingerWeight = 0.1;
constexpr int kFingerVertices = 10;

TEST(PoseLibraryCli, MakeCharacterWithFingersWritesTheSixtyFiveJointLayoutWithSkinnedFingers) {
  TempDir dir("make_character_fingers");
  const CliRun run = run_cli("make-character --fingers -o '" + dir.path + "/c.glb' --json");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_EQ(run.summary["joints"], 65);
  EXPECT_EQ(run.summary["fingers"], true);
  const io::Character c = load_ok(dir.path + "/c.glb");
  ASSERT_EQ(c.skeleton.joint_count(), 65);
  EXPECT_GE(rig::build_body(c.skeleton).pairs.size(), 600u) << "a real character's pair count";
  // Every finger moves skin (the surface's voxels fuse the fingers into a mitten, so each finger
  // joint shares its vertices with the hand and its neighbours), and the loader gives it human
  // finger limits by its Mixamo name.
  for (const std::string side : {"Left", "Right"})
    for (const std::string finger : {"Thumb", "Index", "Middle", "Ring", "Pinky"}) {
      const std::string name = side + "Hand" + finger + "1";
      int joint = -1;
      for (int j = 0; j < c.skeleton.joint_count(); ++j)
        if (c.skeleton.joint(j).name == name) joint = j;
      ASSERT_GE(joint, 0) << name;
      int moved = 0;
      for (size_t v = 0; v < c.skin.joints.size(); ++v)
        for (int k = 0; k < 4; ++k) moved += c.skin.joints[v][k] == joint && c.skin.weights[v][k] >= kFingerWeight;
      EXPECT_GE(moved, kFingerVertices) << name << " moves too little skin";
      EXPECT_TRUE(std::any_of(c.limit_report.begin(), c.limit_report.end(), [&](const std::string& line) {
        return line.rfind(name + ": finger limits", 0) == 0;
      })) << name;
    }
}

}  // namespace
}  // namespace untangle::test

// The generating subcommands end to end: make-character and make-poses reproduce the committed
// assets, and unfold untangles every pose of the library (its motion passes verify).
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/cli_runner.h"
#include "io/character.h"
#include "io/glb_edit.h"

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

}  // namespace
}  // namespace untangle::test

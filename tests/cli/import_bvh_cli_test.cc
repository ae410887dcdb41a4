// untangle-cli import-bvh end to end on a take written by the project (tests/support/bvh_take.h):
// the character it writes passes info and verify, verify finds the hand the take drives through
// the belly, repair clears it; bad takes are exit 2 naming the file and line; output is
// deterministic.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/cli_runner.h"
#include "io/glb_edit.h"
#include "support/bvh_take.h"

namespace untangle::test {
namespace {

std::string write_take(const std::string& dir, const std::string& name, const TakeOptions& options) {
  const std::string path = dir + "/" + name;
  const std::string text = bvh_text(options);
  write_bytes(path, std::vector<uint8_t>(text.begin(), text.end()));
  return path;
}

TEST(ImportBvhCli, ImportedTakeVerifiesFindsTheHandInTheBellyAndRepairs) {
  const TempDir dir("import-bvh");
  const std::string take = write_take(dir.path, "wave.bvh", {});
  const std::string character = dir.path + "/wave.glb";
  const CliRun imported = run_cli("import-bvh " + take + " -o " + character + " --json");
  ASSERT_EQ(imported.exit_code, 0) << imported.out << imported.err;
  EXPECT_EQ(imported.summary["joints"], 31);
  EXPECT_EQ(imported.summary["frames"], 120);
  EXPECT_EQ(imported.summary["unit"], "CMU units (inches / 0.45)");
  EXPECT_NEAR(imported.summary["height"].get<double>(), 1.68, 0.02);

  const CliRun info = run_cli("info " + character + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.out << info.err;
  EXPECT_EQ(info.summary["capsules"], imported.summary["capsules"]);
  EXPECT_EQ(info.summary["pairs"], imported.summary["pairs"]);
  EXPECT_GT(info.summary["pairs"].get<int>(), 50);
  EXPECT_GT(info.summary["min_clearance"].get<double>(), 0.0) << "the rest pose must be clear";

  const CliRun verify = run_cli("verify " + character + " --json");
  EXPECT_EQ(verify.exit_code, 1) << verify.out << verify.err;

  const std::string fixed = dir.path + "/fixed.glb";
  const CliRun repair = run_cli("repair " + character + " -o " + fixed + " --json");
  ASSERT_EQ(repair.exit_code, 0) << repair.out << repair.err;
  const nlohmann::json& clip = repair.summary["animations"][0];
  EXPECT_EQ(clip["name"], "wave");
  ASSERT_EQ(clip["spans"].size(), 1u) << "the hand's visit is the take's only penetration";
  const nlohmann::json& span = clip["spans"][0];
  EXPECT_TRUE(span["fixed"].get<bool>());
  // The span holds the frames the hand stays inside (kThroughFirst..kThroughLast at 30 fps).
  EXPECT_LE(span["begin"].get<double>(), kThroughFirst / 30.0);
  EXPECT_GE(span["end"].get<double>(), kThroughLast / 30.0);
  bool hand_and_trunk = false;
  for (const auto& pair : span["pairs"]) {
    const std::string name = pair.get<std::string>();
    hand_and_trunk |= name.find("RightHand") != std::string::npos && name.find("Spine") != std::string::npos;
  }
  EXPECT_TRUE(hand_and_trunk) << span["pairs"].dump();
  // The span reports how smoothly the take plays there before and after (clip_smoothness.h); the
  // take swings the hand in and out, so it turns there already.
  EXPECT_GT(span["sharpest_corner_before"].get<double>(), 0.0);
  EXPECT_GT(span["sharpest_corner_after"].get<double>(), 0.0);
  // And no hitch the take does not have: its own strays by 11 rad/s where the hand swings.
  EXPECT_LE(span["back_and_forth_after"].get<double>(), span["back_and_forth_before"].get<double>());
  RecordProperty("sharpest_corner_rad_s", std::to_string(span["sharpest_corner_before"].get<double>()) + " -> " +
                                              std::to_string(span["sharpest_corner_after"].get<double>()));
  RecordProperty("jitter", std::to_string(span["jitter_before"].get<int>()) + " -> " +
                               std::to_string(span["jitter_after"].get<int>()));
  RecordProperty("back_and_forth_rad_s", std::to_string(span["back_and_forth_before"].get<double>()) + " -> " +
                                             std::to_string(span["back_and_forth_after"].get<double>()));
  const CliRun clean = run_cli("verify " + fixed + " --json");
  EXPECT_EQ(clean.exit_code, 0) << clean.out << clean.err;
}

TEST(ImportBvhCli, TheTakeWithoutTheHandsVisitVerifiesClean) {
  const TempDir dir("import-bvh-clear");
  TakeOptions options;
  options.hand_through_torso = false;
  options.order = "XYZ";
  const std::string take = write_take(dir.path, "clear.bvh", options);
  const std::string character = dir.path + "/clear.glb";
  ASSERT_EQ(run_cli("import-bvh " + take + " -o " + character).exit_code, 0);
  const CliRun verify = run_cli("verify " + character + " --json");
  EXPECT_EQ(verify.exit_code, 0) << verify.out << verify.err;
  // verify opens the take itself too (load_character reads .bvh).
  EXPECT_EQ(run_cli("verify " + take).exit_code, 0);
}

TEST(ImportBvhCli, OutputIsDeterministicAndLikeCopiesRadii) {
  const TempDir dir("import-bvh-like");
  const std::string take = write_take(dir.path, "wave.bvh", {});
  const std::string a = dir.path + "/a.glb", b = dir.path + "/b.glb", thick = dir.path + "/thick.glb", like = dir.path + "/like.glb";
  ASSERT_EQ(run_cli("import-bvh " + take + " -o " + a).exit_code, 0);
  ASSERT_EQ(run_cli("import-bvh " + take + " -o " + b).exit_code, 0);
  EXPECT_EQ(read_bytes(a), read_bytes(b));
  ASSERT_EQ(run_cli("import-bvh " + take + " -o " + thick + " --radius-scale 1.2").exit_code, 0);
  EXPECT_NE(read_bytes(a), read_bytes(thick));
  const CliRun copied = run_cli("import-bvh " + take + " -o " + like + " --like " + thick + " --json");
  ASSERT_EQ(copied.exit_code, 0) << copied.out << copied.err;
  EXPECT_EQ(copied.summary["radii_from_like"], 30);
  EXPECT_EQ(read_bytes(like), read_bytes(thick)) << "the same radii make the same file";
}

TEST(ImportBvhCli, BadTakesAreExit2NamingFileAndLine) {
  const TempDir dir("import-bvh-bad");
  std::string text = bvh_text({});
  const std::string short_text = text.substr(0, text.rfind('\n', text.size() - 2) + 1);  // the last frame missing
  const std::string truncated = dir.path + "/truncated.bvh";
  write_bytes(truncated, std::vector<uint8_t>(short_text.begin(), short_text.end()));
  const CliRun r = run_cli("import-bvh " + truncated + " -o " + dir.path + "/out.glb");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(truncated + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the file ends after 119 of 120 frames"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path + "/out.glb"));

  const std::string channels = dir.path + "/channels.bvh";
  const std::string four = text.replace(text.find("CHANNELS 3"), 10, "CHANNELS 4");
  write_bytes(channels, std::vector<uint8_t>(four.begin(), four.end()));
  const CliRun c = run_cli("import-bvh " + channels + " -o " + dir.path + "/out.glb --json");
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.out.find(channels + ":9: joint 'LHipJoint' has CHANNELS '4'"), std::string::npos) << c.out;

  EXPECT_EQ(run_cli("import-bvh " + dir.path + "/missing.bvh -o " + dir.path + "/out.glb").exit_code, 2);
  EXPECT_EQ(run_cli("import-bvh " + truncated).exit_code, 2) << "no -o";
  EXPECT_EQ(run_cli("import-bvh " + truncated + " -o x.glb --radius-scale 0").exit_code, 2);
}

}  // namespace
}  // namespace untangle::test

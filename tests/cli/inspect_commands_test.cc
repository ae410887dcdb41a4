// verify, info, and how every subcommand treats bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/cli_runner.h"
#include "io/character.h"
#include "io/glb_edit.h"
#include "rig/euler.h"
#include "rig/forward_kinematics.h"
#include "rig/motion.h"

namespace untangle::test {
namespace {

TEST(InfoCommand, DescribesTheBenchRig) {
  const CliRun run = run_cli("info " + bench("rig.glb") + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.summary["joints"].get<int>(), 22);
  EXPECT_EQ(run.summary["capsules"].get<int>(), 21);
  EXPECT_EQ(run.summary["pairs"].get<int>(), 177);
  EXPECT_GT(run.summary["min_clearance"].get<double>(), 0.0);
}

// --limits wins over the file's limits for the joints it names; info says so; a bad limits file or
// a joint the skeleton lacks is exit 2 naming the file.
TEST(LimitsOption, OverridesTheFilesLimitsAndInfoSaysWhich) {
  const TempDir dir("limits");
  {
    std::ofstream f(dir.path + "/lock.json");
    f << R"({"LeftForeArm": [[0, 0], [0, 0], [0, 0]], "RightForeArm": [[-10, 10], [0, 0], [0, 0]]})";
  }
  const std::string pose = bench("unfold/pose_003.glb");
  const CliRun info = run_cli("info " + pose + " --limits " + dir.path + "/lock.json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("LeftForeArm: limits given on the command line"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("LeftArm: the file's extras.limits_deg"), std::string::npos) << info.out;

  // Unfolding with the left elbow locked leaves it exactly where the pose has it.
  const std::string out = dir.path + "/out.glb";
  const CliRun unfold = run_cli("unfold " + pose + " -o " + out + " --limits " + dir.path + "/lock.json");
  ASSERT_EQ(unfold.exit_code, 0) << unfold.out << unfold.err;
  const io::Character start = load_ok(pose), motion = load_ok(out);
  const int elbow = motion.skeleton.find("LeftForeArm");
  const rig::KeyedMotion& keys = motion.animations.back().keys;
  const Quat held = rig::local_rotation(start.skeleton.joint(elbow), start.pose.segment<3>(3 * elbow));
  for (const auto& key : keys.rotation) EXPECT_LT(rig::rotation_angle_between(held, key[elbow]), 1e-5);

  {
    std::ofstream f(dir.path + "/bad.json");
    f << R"({"LeftForeArm": [[0, 10], [5, -5], [0, 0]]})";
  }
  const CliRun bad = run_cli("info " + pose + " --limits " + dir.path + "/bad.json");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find(dir.path + "/bad.json"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("LeftForeArm"), std::string::npos) << bad.err;
  {
    std::ofstream f(dir.path + "/unknown.json");
    f << R"({"Tail": [[0, 10], [0, 0], [0, 0]]})";
  }
  const CliRun unknown = run_cli("info " + pose + " --limits " + dir.path + "/unknown.json");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("'Tail'"), std::string::npos) << unknown.err;
}

// glTF players slerp every joint between keys: from a tangled pose straight to the rest pose
// drives limbs through each other (../shared/bench/README.md), and verify must say when and which.
TEST(VerifyCommand, ReportsWhenAndWhereStraightSlerpPenetrates) {
  StatusOr<io::Character> pose = io::load_character(bench("unfold/pose_002.glb"));
  ASSERT_TRUE(pose.is_ok());
  rig::Motion straight;
  straight.fps = 2.0;
  straight.frames = {pose->pose, rig::rest_pose(pose->skeleton)};
  straight.frames[1].head<3>() = pose->pose.head<3>();  // keep the root as it is
  const std::string file = make_temp_dir("verify") + "/slerp.glb";
  ASSERT_TRUE(io::save_motion(*pose, straight, "slerp", file).is_ok());
  const CliRun run = run_cli("verify " + file + " --json");
  EXPECT_EQ(run.exit_code, 1) << run.out;
  EXPECT_FALSE(run.summary["intersection_free"].get<bool>());
  EXPECT_GT(run.summary["time"].get<double>(), 0.0);
  EXPECT_LT(run.summary["time"].get<double>(), 0.5);
  EXPECT_NE(run.summary["segments"].get<std::string>().find(" and "), std::string::npos);
}

// Help is asked for before or after the command, and is not an error.
TEST(Help, BeforeOrAfterTheCommandPrintsTheUsageAndExitsZero) {
  for (const char* arguments : {"--help", "help", "repair --help", "interpolate a.glb -h"}) {
    const CliRun run = run_cli(arguments);
    EXPECT_EQ(run.exit_code, 0) << arguments << ": " << run.err;
    EXPECT_NE(run.out.find("repair CLIP.glb -o FIXED.glb"), std::string::npos) << arguments;
    EXPECT_EQ(run.err.find("unknown option"), std::string::npos) << arguments;
  }
}

TEST(BadInput, MissingFileIsNamedAndExitsTwo) {
  const CliRun run = run_cli("info /nonexistent/pose.glb");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("/nonexistent/pose.glb"), std::string::npos) << run.err;
}

TEST(BadInput, TextFileIsNotGltf) {
  const std::string file = make_temp_dir("bad") + "/notes.glb";
  write_bytes(file, {'h', 'e', 'l', 'l', 'o'});
  const CliRun run = run_cli("unfold " + file + " -o " + file + ".out.glb");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(file), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(file + ".out.glb"));
}

TEST(BadInput, PosesOfDifferentSkeletonsAreRefused) {
  GltfParts other = GltfParts::read_glb(bench("pairs/pose_001.glb"));
  other.json["nodes"][other.node("LeftHand")]["name"] = "LeftPaw";
  const std::string dir = make_temp_dir("skeletons");
  other.write_glb(dir + "/other.glb");
  const CliRun run = run_cli("interpolate " + bench("pairs/pose_000.glb") + " " + dir + "/other.glb -o " + dir + "/m.glb");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("other.glb"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/m.glb"));
}

TEST(BadInput, IntersectingStartPoseIsRefusedWithTheSegments) {
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  // Turn the left arm back through the neck (180 degrees about z).
  parts.json["nodes"][parts.node("LeftArm")]["rotation"] = {0.0, 0.0, 1.0, 0.0};
  const std::string dir = make_temp_dir("intersecting");
  parts.write_glb(dir + "/pose.glb");
  const CliRun run = run_cli("unfold " + dir + "/pose.glb -o " + dir + "/m.glb --json");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.summary["error"].get<std::string>().find("already intersects"), std::string::npos);
}

TEST(BadInput, UnknownOptionsAndMissingOutputAreExplained) {
  EXPECT_EQ(run_cli("unfold " + bench("rig.glb") + " --frobnicate").exit_code, 2);
  const CliRun no_output = run_cli("unfold " + bench("rig.glb"));
  EXPECT_EQ(no_output.exit_code, 2);
  EXPECT_NE(no_output.err.find("-o FILE"), std::string::npos);
  EXPECT_EQ(run_cli("unfold " + bench("rig.glb") + " -o x.glb --pin Tail").exit_code, 2);
  EXPECT_EQ(run_cli("dance").exit_code, 2);
}

}  // namespace
}  // namespace untangle::test

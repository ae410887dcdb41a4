// End to end on the real benchmark: every tangled pose unfolds and every pair interpolates into a
// motion that verify passes, that starts (and for pairs ends) on the given poses, and whose glTF
// passes the Khronos validator elsewhere (tests/io).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "cli/cli_runner.h"
#include "io/character.h"
#include "io/glb_edit.h"
#include "rig/euler.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"
#include "solver/energy.h"

namespace untangle::test {
namespace {

std::string case_name(const char* folder, int i) {
  char name[64];
  std::snprintf(name, sizeof name, "%s/pose_%03d.glb", folder, i);
  return name;
}

// Largest rotation angle (degrees) between the joints of `q` and the given key's local rotations.
double degrees_from(const io::Character& motion, const VecX& q, int key) {
  const rig::KeyedMotion& keys = motion.animations.at(0).keys;
  double worst = 0.0;
  for (int j = 0; j < motion.skeleton.joint_count(); ++j) {
    const Quat expected = rig::local_rotation(motion.skeleton.joint(j), q.segment<3>(3 * j));
    worst = std::max(worst, rig::rotation_angle_between(expected, keys.rotation.at(key)[j]) * kRadToDeg);
  }
  return worst;
}

VecX pose_on(const io::Character& target, const std::string& file) {
  StatusOr<io::Character> c = io::load_character(file);
  EXPECT_TRUE(c.is_ok()) << c.status().message();
  StatusOr<VecX> q = io::match_pose(target, *c);
  EXPECT_TRUE(q.is_ok()) << q.status().message();
  return *q;
}

class UnfoldBench : public ::testing::TestWithParam<int> {};

TEST(UntangleCli, UntilClearStopsEarlierThanUnfoldingFullyWithEveryPairClearByTheMargin) {
  const std::string input = bench(case_name("unfold", 0));
  const std::string dir = make_temp_dir("until_clear");
  const CliRun full = run_cli("unfold " + input + " -o " + dir + "/full.glb --json");
  ASSERT_EQ(full.exit_code, 0) << full.err;
  const CliRun clear = run_cli("unfold " + input + " -o " + dir + "/clear.glb --until-clear 25 --json");
  ASSERT_EQ(clear.exit_code, 0) << clear.err;
  EXPECT_EQ(clear.summary["stop_reason"].get<std::string>(), "clear");
  EXPECT_GE(clear.summary["min_clearance_last"].get<double>(), 0.025);
  EXPECT_GT(clear.summary["steps"].get<int>(), 0) << "the start is not yet 25 mm clear";
  EXPECT_LT(clear.summary["steps"].get<int>(), full.summary["steps"].get<int>());
  EXPECT_NE(clear.summary["stop"].get<std::string>().find("25 mm"), std::string::npos);
  const CliRun bad = run_cli("unfold " + input + " -o " + dir + "/bad.glb --until-clear -1");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--until-clear"), std::string::npos) << bad.err;
}

TEST_P(UnfoldBench, UnfoldsIntoAVerifiedMotionFromTheGivenPose) {
  const std::string input = bench(case_name("unfold", GetParam()));
  const std::string output = make_temp_dir("unfold") + "/motion.glb";
  const CliRun run = run_cli("unfold " + input + " -o " + output + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.summary["ok"].get<bool>());
  EXPECT_LT(run.summary["energy_last"].get<double>(), 0.8 * run.summary["energy_first"].get<double>());

  const CliRun verify = run_cli("verify " + output + " --json");
  EXPECT_EQ(verify.exit_code, 0) << verify.out << verify.err;
  EXPECT_TRUE(verify.summary["intersection_free"].get<bool>());

  StatusOr<io::Character> motion = io::load_character(output);
  ASSERT_TRUE(motion.is_ok()) << motion.status().message();
  ASSERT_EQ(motion->animations.size(), 1u);
  EXPECT_EQ(motion->animations[0].name, "unfold");
  EXPECT_LT(degrees_from(*motion, pose_on(*motion, input), 0), 0.01);
}

INSTANTIATE_TEST_SUITE_P(AllPoses, UnfoldBench, ::testing::Range(0, 12));

class InterpolateBench : public ::testing::TestWithParam<int> {};

TEST_P(InterpolateBench, InterpolatesIntoAVerifiedMotionBetweenBothPoses) {
  const std::string a = bench(case_name("pairs", 2 * GetParam()));
  const std::string b = bench(case_name("pairs", 2 * GetParam() + 1));
  const std::string output = make_temp_dir("interpolate") + "/motion.glb";
  const CliRun run = run_cli("interpolate " + a + " " + b + " -o " + output + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.summary["ok"].get<bool>());

  const CliRun verify = run_cli("verify " + output);
  EXPECT_EQ(verify.exit_code, 0) << verify.out << verify.err;

  StatusOr<io::Character> motion = io::load_character(output);
  ASSERT_TRUE(motion.is_ok()) << motion.status().message();
  ASSERT_EQ(motion->animations.size(), 1u);
  const int last = static_cast<int>(motion->animations[0].keys.times.size()) - 1;
  EXPECT_LT(degrees_from(*motion, pose_on(*motion, a), 0), 0.01);
  EXPECT_LT(degrees_from(*motion, pose_on(*motion, b), last), 0.01);
}

INSTANTIATE_TEST_SUITE_P(AllPairs, InterpolateBench, ::testing::Range(0, 6));

// Two tangled poses whose direct walk stalls (0.49 rad apart after ~1200 iterations): the fallback
// goes through both unfolded poses, says so, and the motion still verifies and ends on both poses.
TEST(SolveCommands, StalledInterpolationFallsBackThroughTheUnfoldedPoses) {
  const std::string a = bench("unfold/pose_000.glb"), b = bench("unfold/pose_004.glb");
  const std::string output = make_temp_dir("fallback") + "/motion.glb";
  const CliRun run = run_cli("interpolate " + a + " " + b + " -o " + output + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.summary["route"].get<std::string>(), "through unfolded poses");
  EXPECT_NE(run.summary["detail"].get<std::string>().find("stalled"), std::string::npos);
  EXPECT_EQ(run_cli("verify " + output).exit_code, 0);
  StatusOr<io::Character> motion = io::load_character(output);
  ASSERT_TRUE(motion.is_ok());
  const int last = static_cast<int>(motion->animations[0].keys.times.size()) - 1;
  EXPECT_LT(degrees_from(*motion, pose_on(*motion, a), 0), 0.01);
  EXPECT_LT(degrees_from(*motion, pose_on(*motion, b), last), 0.01);
}

// A pinned foot can keep smoothing from rounding what it straightened: the motion written never
// turns more sharply than the raw solver path (it is then the raw path), and it verifies.
TEST(SolveCommands, PinnedInterpolationIsNeverSharperThanTheRawPath) {
  const std::string a = bench("unfold/pose_000.glb"), b = bench("unfold/pose_004.glb");
  const std::string dir = make_temp_dir("pinned_interp");
  const CliRun smooth = run_cli("interpolate " + a + " " + b + " -o " + dir + "/s.glb --pin LeftFoot --json");
  const CliRun raw = run_cli("interpolate " + a + " " + b + " -o " + dir + "/r.glb --pin LeftFoot --no-smooth --json");
  ASSERT_EQ(smooth.exit_code, 0) << smooth.err;
  ASSERT_EQ(raw.exit_code, 0) << raw.err;
  EXPECT_LE(smooth.summary["sharpest_corner_deg"].get<double>(), raw.summary["sharpest_corner_deg"].get<double>() + 1e-9);
  EXPECT_EQ(run_cli("verify " + dir + "/s.glb").exit_code, 0);
}

TEST(SolveCommands, SameInputWritesTheSameBytes) {
  const std::string input = bench("unfold/pose_003.glb");
  const std::string dir = make_temp_dir("determinism");
  ASSERT_EQ(run_cli("unfold " + input + " -o " + dir + "/a.glb").exit_code, 0);
  ASSERT_EQ(run_cli("unfold " + input + " -o " + dir + "/b.glb").exit_code, 0);
  EXPECT_EQ(read_bytes(dir + "/a.glb"), read_bytes(dir + "/b.glb"));
}

TEST(SolveCommands, ExistingOutputIsReplacedWhole) {
  const std::string dir = make_temp_dir("replace");
  write_bytes(dir + "/motion.glb", {'o', 'l', 'd'});
  ASSERT_EQ(run_cli("unfold " + bench("unfold/pose_001.glb") + " -o " + dir + "/motion.glb").exit_code, 0);
  EXPECT_TRUE(io::load_character(dir + "/motion.glb").is_ok());
}

// B with one bone 4 cm longer is another character, even with every joint name the same: refused
// (exit 2) before anything is solved, naming B as the file that differs and both lengths.
TEST(SolveCommands, InterpolatingAnotherCharacterIsRefusedNamingTheFileThatDiffers) {
  const std::string dir = make_temp_dir("other-character");
  GltfParts longer = GltfParts::read_glb(bench("pairs/pose_001.glb"));
  // LeftHand's translation is the bone from LeftForeArm to LeftHand (0.26 m): 'LeftForeArm'.
  longer.scale_bone("LeftHand", 0.30 / 0.26);
  longer.write_glb(dir + "/long_forearm.glb");
  const std::string a = bench("pairs/pose_000.glb"), b = dir + "/long_forearm.glb";
  const CliRun run = run_cli("interpolate " + a + " " + b + " -o " + dir + "/m.glb --json");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_FALSE(run.summary["ok"].get<bool>());
  EXPECT_EQ(run.summary["error"].get<std::string>(),
            b + " is not the same character as " + a + ": bone 'LeftForeArm' is 0.260 m long in " + a + " and 0.300 m in " + b);
  EXPECT_FALSE(std::filesystem::exists(dir + "/m.glb"));
}

// A whose capsules are 3 mm thicker on two segments: B's pose (clear on B's own body) would
// intersect on A's body, and the old order of checks blamed B for it ("pose_000.glb: the pose
// already intersects"). The difference of characters is what is wrong, and is what is said.
TEST(SolveCommands, ContactOnlyOnAnotherCharactersBodyIsNotBlamedOnB) {
  const std::string dir = make_temp_dir("thicker");
  GltfParts thick = GltfParts::read_glb(bench("pairs/pose_001.glb"));
  // Segments LeftUpLeg and RightArm (radii on their child joints), 3.5 mm apart in pose_000.
  for (const char* child : {"LeftLeg", "RightForeArm"}) {
    auto& radius = thick.json["nodes"][thick.node(child)]["extras"]["radius"];
    radius = radius.get<double>() + 0.003;
  }
  thick.write_glb(dir + "/thick.glb");
  const std::string a = dir + "/thick.glb", b = bench("pairs/pose_000.glb");
  {  // The premise: B's own pose is clear on B, intersects on A, and A's pose is clear on A.
    StatusOr<io::Character> ca = io::load_character(a), cb = io::load_character(b);
    ASSERT_TRUE(ca.is_ok() && cb.is_ok());
    ASSERT_EQ(ca->skeleton.joint_count(), cb->skeleton.joint_count());
    for (int j = 0; j < cb->skeleton.joint_count(); ++j) ASSERT_EQ(ca->skeleton.joint(j).name, cb->skeleton.joint(j).name);
    const rig::Body body_a = rig::build_body(ca->skeleton), body_b = rig::build_body(cb->skeleton);
    const solver::RepulsiveEnergy on_a(ca->skeleton, body_a), on_b(cb->skeleton, body_b);  // they keep references
    ASSERT_GT(on_b.evaluate(cb->pose).min_clearance, 0.0);
    ASSERT_LT(on_a.evaluate(cb->pose).min_clearance, 0.0);
    ASSERT_GT(on_a.evaluate(ca->pose).min_clearance, 0.0);
  }
  const CliRun run = run_cli("interpolate " + a + " " + b + " -o " + dir + "/m.glb --json");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  const std::string error = run.summary["error"].get<std::string>();
  EXPECT_EQ(error.find("already intersects"), std::string::npos) << error;
  EXPECT_EQ(error.rfind(b + " is not the same character as " + a + ": bone ", 0), 0u) << error;
  EXPECT_NE(error.find("0.073 m in " + a), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(dir + "/m.glb"));
}

TEST(SolveCommands, SolverFallingShortExitsThreeAndWritesNothing) {
  const std::string dir = make_temp_dir("cap");
  const CliRun run = run_cli("unfold " + bench("unfold/pose_000.glb") + " -o " + dir + "/m.glb --max-steps 3 --json");
  EXPECT_EQ(run.exit_code, 3) << run.out;
  EXPECT_FALSE(run.summary["ok"].get<bool>());
  EXPECT_NE(run.summary["error"].get<std::string>().find("iteration cap"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/m.glb"));
  EXPECT_TRUE(std::filesystem::is_empty(dir));  // no temp file left behind either
}

TEST(SolveCommands, PinnedFootStaysOnItsSpot) {
  const std::string dir = make_temp_dir("pin");
  const std::string input = bench("unfold/pose_004.glb");
  const CliRun run = run_cli("unfold " + input + " -o " + dir + "/m.glb --pin LeftFoot --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  StatusOr<io::Character> motion = io::load_character(dir + "/m.glb");
  ASSERT_TRUE(motion.is_ok());
  const rig::Skeleton& s = motion->skeleton;
  const int foot = s.find("LeftFoot");
  const Vec3 start = rig::joint_positions(s, motion->pose)[foot];
  double drift = 0.0;
  for (const std::vector<Quat>& key : motion->animations[0].keys.rotation) {
    VecX q(s.coordinate_count());
    for (int j = 0; j < s.joint_count(); ++j) q.segment<3>(3 * j) = rig::coordinates_from_local_rotation(s.joint(j), key[j]);
    drift = std::max(drift, (rig::joint_positions(s, q)[foot] - start).norm());
  }
  EXPECT_LT(drift, 0.005);
  EXPECT_TRUE(run.summary["smoothed"].get<bool>());  // pinned runs are smoothed too, the pin held
}

}  // namespace
}  // namespace untangle::test

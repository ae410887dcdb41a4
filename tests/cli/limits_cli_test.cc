// The stated limits through the built untangle-cli (README "Limits and safety"): each refusal is
// exit 2 (an input limit) or 3 (a budget) with a sentence naming the limit, the count found and
// the flag that raises it; the flag does raise it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "cli/cli_runner.h"
#include "io/character.h"
#include "io/glb_edit.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"
#include "solver/energy.h"

namespace untangle::test {
namespace {

// `timeout` ends a hanging run with exit 124 instead of hanging the test binary.
CliRun run_bounded(const std::string& arguments) { return run_cli_via("timeout 60", arguments); }

void expect_refusal(const CliRun& run, int code, const std::string& path, const std::vector<std::string>& words) {
  EXPECT_EQ(run.exit_code, code) << run.err;
  EXPECT_EQ(run.err.rfind("untangle-cli: " + path + ": ", 0), 0u) << run.err;
  for (const std::string& w : words) EXPECT_NE(run.err.find(w), std::string::npos) << w << " in: " << run.err;
}

// The rig with `extra` more joints in its skin under the head: a chain, or a binary tree (each new
// joint the child of the one (i - 1) / 2 before it), a millimetre apart.
std::string rig_with_extra_joints(const std::string& dir, int extra, bool chain) {
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  auto& nodes = parts.json["nodes"];
  auto& joints = parts.json["skins"][0]["joints"];
  const int head = parts.node("Head");
  const int first = static_cast<int>(nodes.size());
  for (int i = 0; i < extra; ++i) {
    nodes.push_back({{"translation", {0.0, 0.001, 0.0}}});
    const int parent = i == 0 ? head : first + (chain ? i - 1 : (i - 1) / 2);
    nodes[parent]["children"].push_back(first + i);
    joints.push_back(first + i);
  }
  const std::string path = dir + (chain ? "/chain.glb" : "/tree.glb");
  parts.write_glb(path);
  return path;
}

TEST(Limits, HugeSkeletonsAreRefusedBeforeAnyWork) {
  // 10,000 joints in a tree made `unfold` run past 20 s and 1 GB before the limit, and a chain of
  // 100,000 made `info` take 40 s.
  const TempDir dir("limits-joints");
  const std::string tree = rig_with_extra_joints(dir.path, 10000 - 22, false);
  expect_refusal(run_bounded("unfold " + tree + " -o " + dir.path + "/m.glb"), 2, tree,
                 {"10000 joints", "more than the 1000", "--max-joints"});
  const std::string chain = rig_with_extra_joints(dir.path, 100000 - 22, true);
  expect_refusal(run_bounded("info " + chain), 2, chain, {"100000 joints", "more than the 1000", "--max-joints"});
  expect_refusal(run_bounded("verify " + chain), 2, chain, {"100000 joints"});
  EXPECT_FALSE(std::filesystem::exists(dir.path + "/m.glb"));
}

TEST(Limits, EachInputLimitNamesItsFlagAndTheFlagRaisesIt) {
  // The bench rig has 22 joints; its unfolded motion has a key per frame.
  const TempDir dir("limits-flags");
  const std::string rig = bench("rig.glb");
  expect_refusal(run_cli("info " + rig + " --max-joints 21"), 2, rig, {"22 joints", "more than the 21", "--max-joints"});
  EXPECT_EQ(run_cli("info " + rig + " --max-joints 22").exit_code, 0);

  const CliRun info = run_cli("info " + rig + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const int pairs = info.summary["pairs"];
  expect_refusal(run_cli("info " + rig + " --max-pairs " + std::to_string(pairs - 1)), 2, rig,
                 {std::to_string(pairs) + " pairs", "more than the " + std::to_string(pairs - 1), "--max-pairs"});
  EXPECT_EQ(run_cli("info " + rig + " --max-pairs " + std::to_string(pairs)).exit_code, 0);

  const std::string motion = dir.path + "/motion.glb";
  const CliRun unfold = run_cli("unfold " + bench("unfold/pose_000.glb") + " -o " + motion + " --json");
  ASSERT_EQ(unfold.exit_code, 0) << unfold.err;
  const int frames = unfold.summary["frames"];
  expect_refusal(run_cli("verify " + motion + " --max-keys " + std::to_string(frames - 1)), 2, motion,
                 {"more than the " + std::to_string(frames - 1), "key times", "--max-keys"});
  EXPECT_EQ(run_cli("verify " + motion + " --max-keys " + std::to_string(frames)).exit_code, 0);
  // What would be written is held to the same limit, before its frames are made.
  const std::string fewer = dir.path + "/fewer.glb";
  const CliRun capped = run_cli("unfold " + bench("unfold/pose_000.glb") + " -o " + fewer + " --max-keys " +
                                std::to_string(frames - 1));
  expect_refusal(capped, 2, fewer, {"would have " + std::to_string(frames) + " frames", "--max-keys", "--speed"});
  EXPECT_FALSE(std::filesystem::exists(fewer));
}

TEST(Limits, LimitFlagsAreParsedStrictly) {
  const std::string head = "info " + bench("rig.glb") + " ";
  for (const std::string bad : {"--max-joints 0", "--max-joints 1e3", "--max-keys -1", "--max-pairs 2.5",
                                "--verify-budget 0", "--time-limit 0", "--time-limit inf", "--time-limit 1e9"}) {
    const CliRun run = run_cli(head + bad);
    EXPECT_EQ(run.exit_code, 2) << bad;
    EXPECT_EQ(run.err.rfind("untangle-cli: " + bad.substr(0, bad.find(' ')) + " takes ", 0), 0u) << run.err;
  }
}

// The left arm lowered (about z) until its hand is 20 um from the body, then twisted about its own
// straight bone back and forth by 170 degrees between keys: the capsules never move, but the
// bound the check certifies with counts the twist, so every sub-interval stays open down to
// micrometres. 11 keys took verify 47-62 s before it had a budget.
std::string grazing_twist(const std::string& dir) {
  const io::Character rig = load_ok(bench("rig.glb"));
  const rig::Body body = rig::build_body(rig.skeleton);
  const solver::RepulsiveEnergy energy(rig.skeleton, body);
  const int arm = rig.skeleton.find("LeftArm");
  auto clearance = [&](double down) {
    VecX q = rig.pose;
    q.segment<3>(3 * arm) = rig::coordinates_from_local_rotation(rig.skeleton.joint(arm),
                                                                 Quat(Eigen::AngleAxisd(-down, Vec3::UnitZ())));
    return energy.evaluate(q).min_clearance;
  };
  // 2 µm: at 20 µm the check, posing instants by their quaternions, certified the whole twist
  // (655,362 instants) in 0.3 s, inside the time limit below; ten times closer needs ten times the instants.
  constexpr double kGraze = 2e-6;  // metres
  double lo = 0.0, hi = 0.5 * M_PI;  // clear at lo, touching at hi
  EXPECT_GT(clearance(lo), kGraze);
  EXPECT_LT(clearance(hi), 0.0);
  for (int i = 0; i < 60; ++i) (clearance(0.5 * (lo + hi)) > kGraze ? lo : hi) = 0.5 * (lo + hi);
  std::vector<float> times, rotation;
  constexpr double kTwist = 85.0 * M_PI / 180.0;
  for (int k = 0; k < 11; ++k) {
    times.push_back(static_cast<float>(k));
    const Quat q = Eigen::AngleAxisd(-lo, Vec3::UnitZ()) * Eigen::AngleAxisd(k % 2 ? kTwist : -kTwist, Vec3::UnitX());
    for (const double c : {q.x(), q.y(), q.z(), q.w()}) rotation.push_back(static_cast<float>(c));
  }
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  parts.add_rotation_animation("graze", times, {{parts.node("LeftArm"), rotation}});
  const std::string path = dir + "/graze.glb";
  parts.write_glb(path);
  return path;
}

TEST(Limits, VerifyStopsAtItsBudgetOnAGrazingTwist) {
  const TempDir dir("limits-graze");
  const std::string path = grazing_twist(dir.path);
  const CliRun run = run_bounded("verify " + path + " --json");
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_EQ(run.summary["ok"], false);
  EXPECT_EQ(run.summary["decided"], false);
  EXPECT_NE(run.err.find("animation 'graze' could not be certified between t = 0 and 1 s"), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("budget of 20000 poses between two keys (--verify-budget N raises it)"), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("neither clean nor a penetration"), std::string::npos) << run.err;
  // With the budget raised past reach, the time limit is what stops it, and says so.
  const CliRun timed = run_bounded("verify " + path + " --verify-budget 1000000000 --time-limit 0.5");
  EXPECT_EQ(timed.exit_code, 3) << timed.err;
  EXPECT_NE(timed.err.find("stopped at the time limit of 0.5 s (--time-limit S raises it)"), std::string::npos)
      << timed.err;
}

TEST(Limits, AnimationsGivenAsAnObjectDoNotVerify) {
  const TempDir dir("limits-animations");
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  parts.json["animations"] = nlohmann::json::object();
  const std::string path = dir.path + "/objects.glb";
  parts.write_glb(path);
  expect_refusal(run_cli("verify " + path), 2, path, {"'animations' is an object"});
}

}  // namespace
}  // namespace untangle::test

// untangle-cli repair on the benchmark: the per-joint slerp between the two postures of a pair — the
// clip a glTF player makes of two key poses, penetrating by 6-16 cm — comes back intersection-free
// at every instant, with the same duration, first and last pose, and less change than any other
// clear motion the project makes for that pair (interpolate's).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "cli/cli_runner.h"
#include "io/character.h"
#include "io/glb_edit.h"
#include "rig/euler.h"
#include "rig/forward_kinematics.h"
#include "rig/motion.h"
#include "solver/clip_smoothness.h"

namespace untangle::test {
namespace {

constexpr int kSamples = 101;
constexpr double kSlerpSeconds = 1.0;
// The repaired slerp's sharpest corner against the slerp's own (its start and stop at full speed):
// no sharper, up to the rounding of float keys. It was 1.21-1.23 times the slerp's on pairs 0 and
// 2 while the route around, timed evenly, arrived faster than the slerp did; pulled key by key it
// was up to 19 times.
constexpr double kCornerRatio = 1.0 + 1e-6;

// Local rotations of a keyed motion at time t, as glTF plays it.
std::vector<Quat> sample(const rig::KeyedMotion& m, double t) {
  if (t <= m.times.front()) return m.rotation.front();
  if (t >= m.times.back()) return m.rotation.back();
  const size_t i = static_cast<size_t>(std::upper_bound(m.times.begin(), m.times.end(), t) - m.times.begin()) - 1;
  const double u = (t - m.times[i]) / (m.times[i + 1] - m.times[i]);
  std::vector<Quat> out(m.rotation[i].size());
  for (size_t j = 0; j < out.size(); ++j) out[j] = m.rotation[i][j].slerp(u, m.rotation[i + 1][j]);
  return out;
}

// How far a motion strays from the slerp clip: the mean over its normalised time of the summed
// joint rotation angles between the two (radians).
double change_from(const rig::KeyedMotion& motion, const rig::KeyedMotion& slerp) {
  double total = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double u = double(i) / (kSamples - 1);
    const std::vector<Quat> a = sample(motion, motion.times.front() + u * (motion.times.back() - motion.times.front()));
    const std::vector<Quat> b = sample(slerp, slerp.times.front() + u * (slerp.times.back() - slerp.times.front()));
    for (size_t j = 0; j < a.size(); ++j) total += rig::rotation_angle_between(a[j], b[j]);
  }
  return total / kSamples;
}

// The slerp clip from pair `p`'s first posture to its second, as a file.
std::string write_slerp(int p, const std::string& dir) {
  const io::Character a = load_ok(bench("pairs/pose_" + std::string(p < 5 ? "00" : "0") + std::to_string(2 * p) + ".glb"));
  const std::string second = std::to_string(2 * p + 1);
  const io::Character b = load_ok(bench("pairs/pose_" + std::string(2 * p + 1 < 10 ? "00" : "0") + second + ".glb"));
  rig::Motion slerp;
  slerp.fps = 1.0 / kSlerpSeconds;
  slerp.frames = {a.pose, b.pose};
  const std::string file = dir + "/slerp.glb";
  EXPECT_TRUE(io::save_motion(a, slerp, "slerp", file).is_ok());
  return file;
}

class RepairBench : public ::testing::TestWithParam<int> {};

TEST_P(RepairBench, RepairsTheSlerpOfAPairWithLessChangeThanInterpolate) {
  const TempDir dir("repair");
  const std::string clip = write_slerp(GetParam(), dir.path);
  ASSERT_EQ(run_cli("verify " + clip).exit_code, 1) << "the slerp must penetrate";

  const std::string fixed = dir.path + "/fixed.glb";
  const CliRun repair = run_cli("repair " + clip + " -o " + fixed + " --json");
  ASSERT_EQ(repair.exit_code, 0) << repair.out << repair.err;
  const nlohmann::json& report = repair.summary["animations"][0];
  EXPECT_EQ(report["name"], "slerp");
  ASSERT_FALSE(report["spans"].empty());
  for (const nlohmann::json& span : report["spans"]) {
    EXPECT_TRUE(span["fixed"].get<bool>());
    EXPECT_FALSE(span["pairs"].empty());
    EXPECT_GT(span["max_joint_change_deg"].get<double>(), 0.0);
    // The slerp turns at its ends (it starts and stops at full speed), so every span has a corner.
    EXPECT_GT(span["sharpest_corner_before"].get<double>(), 0.0);
    EXPECT_GT(span["sharpest_corner_after"].get<double>(), 0.0);
    EXPECT_LE(span["sharpest_corner_after"].get<double>(), kCornerRatio * span["sharpest_corner_before"].get<double>());
    RecordProperty("sharpest_corner_rad_s", std::to_string(span["sharpest_corner_before"].get<double>()) + " -> " +
                                                std::to_string(span["sharpest_corner_after"].get<double>()));
    RecordProperty("jitter", std::to_string(span["jitter_before"].get<int>()) + " -> " +
                                 std::to_string(span["jitter_after"].get<int>()));
    // No jitter of its own: no more reversals than the slerp has, but for one (slerp 1's repair
    // reverses once, by 0.04 rad/s, where the slerp never does). With its route relaxed to the
    // output motion's five-degree corners four of the six repairs reversed 2-15 times more.
    EXPECT_LE(span["jitter_after"].get<int>(), span["jitter_before"].get<int>() + 1);
    // No hitch: the slerp never strays (its back-and-forth is 0), and the repaired clip no more
    // than a tenth of the slerp's sharpest change of speed (a route timed into the slerp's second
    // checked limbs by 0.5-4 rad/s within a twelfth of a second before moves were held to it).
    EXPECT_LT(span["back_and_forth_after"].get<double>(),
              solver::kJitterComparable * span["sharpest_corner_before"].get<double>());
    RecordProperty("back_and_forth_rad_s", std::to_string(span["back_and_forth_before"].get<double>()) + " -> " +
                                               std::to_string(span["back_and_forth_after"].get<double>()));
  }
  const CliRun verify = run_cli("verify " + fixed + " --json");
  EXPECT_EQ(verify.exit_code, 0) << verify.out;

  const io::Character before_file = load_ok(clip), after_file = load_ok(fixed);
  const rig::KeyedMotion& before = before_file.animations[0].keys;
  ASSERT_EQ(after_file.animations.size(), 1u);
  const rig::KeyedMotion& after = after_file.animations[0].keys;
  EXPECT_EQ(after.times.front(), before.times.front());
  EXPECT_EQ(after.times.back(), before.times.back());
  for (size_t j = 0; j < before.rotation[0].size(); ++j) {
    EXPECT_LT(rig::rotation_angle_between(after.rotation.front()[j], before.rotation.front()[j]), 1e-6);
    EXPECT_LT(rig::rotation_angle_between(after.rotation.back()[j], before.rotation.back()[j]), 1e-6);
  }

  const std::string interpolated = dir.path + "/interpolated.glb";
  const std::string b = bench("pairs/pose_" + std::string(2 * GetParam() + 1 < 10 ? "00" : "0") +
                              std::to_string(2 * GetParam() + 1) + ".glb");
  ASSERT_EQ(run_cli("interpolate " + bench("pairs/pose_" + std::string(GetParam() < 5 ? "00" : "0") +
                                           std::to_string(2 * GetParam()) + ".glb") +
                    " " + b + " -o " + interpolated)
                .exit_code,
            0);
  const double repaired_change = change_from(after, before);
  const io::Character interpolated_file = load_ok(interpolated);
  const double interpolated_change = change_from(interpolated_file.animations.back().keys, before);
  RecordProperty("repaired_change_rad", std::to_string(repaired_change));
  RecordProperty("interpolated_change_rad", std::to_string(interpolated_change));
  EXPECT_LT(repaired_change, interpolated_change);
}

// Pair 5 included: its route is walked from the clip's float-rounded keys (repair_keys' pose_near
// reads a hair outside a locked axis as inside, not as the Euler twin half a turn out).
INSTANTIATE_TEST_SUITE_P(Pairs, RepairBench, ::testing::Range(0, 6));

// Where neither pushing out nor a route around clears a span, repair says which span and writes
// nothing: here the penetrating arm is pinned where the clip has it at every key (so it cannot be
// pushed out, and no route holds the pins, which move with the clip).
TEST(RepairCommand, ASpanItCannotFixIsRefusedWithItsSpans) {
  const TempDir dir("repair-refused");
  const std::string clip = write_slerp(5, dir.path), fixed = dir.path + "/fixed.glb";
  const CliRun run = run_cli("repair " + clip + " -o " + fixed + " --json --pin LeftHand --pin LeftForeArm --pin LeftArm");
  ASSERT_EQ(run.exit_code, 3) << run.out;
  EXPECT_FALSE(run.summary["ok"].get<bool>());
  bool unfixed = false;
  for (const nlohmann::json& span : run.summary["animations"][0]["spans"]) unfixed = unfixed || !span["fixed"].get<bool>();
  EXPECT_TRUE(unfixed);
  EXPECT_NE(run.err.find("NOT FIXED"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(fixed));
}

TEST(RepairCommand, AClearClipIsWrittenUnchanged) {
  const TempDir dir("repair-clear");
  const io::Character a = load_ok(bench("pairs/pose_000.glb"));
  rig::Motion still;
  still.fps = 1.0;
  still.frames = {a.pose, a.pose};
  const std::string clip = dir.path + "/still.glb", fixed = dir.path + "/fixed.glb";
  ASSERT_TRUE(io::save_motion(a, still, "still", clip).is_ok());
  const CliRun run = run_cli("repair " + clip + " -o " + fixed);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("nothing changed"), std::string::npos) << run.out;
  const io::Character before_file = load_ok(clip), after_file = load_ok(fixed);
  const rig::KeyedMotion& before = before_file.animations[0].keys;
  const rig::KeyedMotion& after = after_file.animations[0].keys;
  ASSERT_EQ(after.times, before.times);
  for (size_t k = 0; k < before.times.size(); ++k)
    for (size_t j = 0; j < before.rotation[k].size(); ++j)
      EXPECT_LT(rig::rotation_angle_between(after.rotation[k][j], before.rotation[k][j]), 1e-6);
}

TEST(RepairCommand, ChoosingAClipIsExplicitAndBadChoicesAreNamed) {
  const TempDir dir("repair-choice");
  const std::string clip = write_slerp(0, dir.path);
  const CliRun none = run_cli("repair " + bench("pairs/pose_000.glb") + " -o " + dir.path + "/x.glb");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("no animation"), std::string::npos) << none.err;
  const CliRun missing = run_cli("repair " + clip + " --animation walk -o " + dir.path + "/x.glb");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("'walk'"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("'slerp'"), std::string::npos) << missing.err;
  const CliRun pin = run_cli("repair " + clip + " --pin Tail -o " + dir.path + "/x.glb");
  EXPECT_EQ(pin.exit_code, 2);
  EXPECT_NE(pin.err.find("'Tail'"), std::string::npos) << pin.err;
  const CliRun margin = run_cli("repair " + clip + " --margin 500 -o " + dir.path + "/x.glb");
  EXPECT_EQ(margin.exit_code, 2);
  EXPECT_NE(margin.err.find("--margin"), std::string::npos) << margin.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path + "/x.glb"));
}

}  // namespace
}  // namespace untangle::test

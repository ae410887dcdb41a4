// untangle-cli end to end on characters shaped as real exporters write them (tests/support/
// real_rigs.h): a hand pushed into the chest is refused, never "unfolded" and called clear.
#include <gtest/gtest.h>

#include "cli/cli_runner.h"
#include "rig/euler.h"
#include "rig/skinning.h"
#include "rig/forward_kinematics.h"
#include "io/character.h"
#include "io/glb_edit.h"
#include "mesh/vtk_export.h"
#include "rig/body.h"
#include "solver/energy.h"
#include "support/real_rigs.h"

namespace untangle::test {
namespace {

Quat from_to(const Vec3& a, const Vec3& b) { return Quat::FromTwoVectors(a, b.normalized()); }

// The 65-joint Mixamo-shaped rig with skinned fingers, written in `style` to dir/rig.glb and read back.
struct Rig {
  mesh::CharacterModel model;
  io::WriteStyle style;
  io::Character character;
};

Rig fingered_rig(const std::string& dir, const io::WriteStyle& style) {
  Rig rig{testing::fingered_rig_model(), style, {}};
  rig.character = load_ok(testing::write_rig(rig.model, style, dir, "rig"));
  return rig;
}

class RealRigCli : public ::testing::TestWithParam<int> {};

TEST_P(RealRigCli, AHandInsideTheChestIsRefused) {
  const testing::ExporterStyle e = testing::exporter_styles()[GetParam()];
  const TempDir dir("hand_in_chest");
  const mesh::CharacterModel model = testing::fingered_rig_model();
  const std::string rig_file = testing::write_rig(model, e.style, dir.path, e.name);
  const io::Character ch = load_ok(rig_file);
  const VecX q = testing::hand_in_chest(ch.skeleton, ch.pose, model, e.style);
  const rig::Body body = rig::build_body(ch.skeleton);
  const solver::EnergySample sample = solver::RepulsiveEnergy(ch.skeleton, body).evaluate(q);
  EXPECT_LT(sample.min_clearance, -0.08) << "the hand's capsules are deep in the chest's";
  const std::string pose = dir.path + "/hand_in_chest.glb";
  ASSERT_TRUE(io::save_pose(ch, q, pose).is_ok());

  const CliRun unfold = run_cli("unfold " + pose + " -o " + dir.path + "/out.glb --json");
  EXPECT_EQ(unfold.exit_code, 2) << unfold.out << unfold.err;
  EXPECT_NE((unfold.out + unfold.err).find("intersect"), std::string::npos) << unfold.out << unfold.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path + "/out.glb"));
  const CliRun verify = run_cli("verify " + pose);
  EXPECT_EQ(verify.exit_code, 1) << verify.out << verify.err;
  // The rest pose of the same file is clear: the refusal is about the pose, not the character.
  const CliRun rest = run_cli("verify " + rig_file);
  EXPECT_EQ(rest.exit_code, 0) << rest.out << rest.err;
}

INSTANTIATE_TEST_SUITE_P(Exporters, RealRigCli, ::testing::Range(0, static_cast<int>(testing::exporter_styles().size())),
                         [](const ::testing::TestParamInfo<int>& info) { return testing::exporter_styles()[info.param].name; });

}  // namespace
}  // namespace untangle::test

namespace untangle::test {
namespace {

// Arms folded in front of the chest: the left forearm above the right, both clear of the body.
std::vector<std::pair<std::string, Quat>> arms_folded() {
  const Vec3 x = Vec3::UnitX();
  return {{"LeftArm", from_to(x, Vec3(0, -0.3, 1).normalized())},   {"LeftForeArm", from_to(x, Vec3(-1, 0.1, 0.0))},
          {"RightArm", from_to(-x, Vec3(0, -1, 1))},   {"RightForeArm", from_to(-x, Vec3(1, -0.25, 0.2))}};
}

// Arms hanging a little forward, the way people stand.
std::vector<std::pair<std::string, Quat>> arms_hanging() {
  const Vec3 x = Vec3::UnitX();
  return {{"LeftArm", from_to(x, Vec3(0.2, -1, 0.1))},   {"LeftForeArm", from_to(x, Vec3(0.12, -1, 0.35))},
          {"RightArm", from_to(-x, Vec3(-0.2, -1, 0.1))}, {"RightForeArm", from_to(-x, Vec3(-0.12, -1, 0.35))}};
}

VecX posed(const io::Character& ch, const mesh::CharacterModel& model, const io::WriteStyle& style,
          const std::vector<std::pair<std::string, Quat>>& turns) {
  std::vector<std::pair<std::string, Quat>> named;
  for (const auto& [n, q] : turns) named.push_back({testing::loaded_name(model, style, n), q});
  return testing::within_limits(ch.skeleton, testing::turn_bones(ch.skeleton, ch.pose, named));
}

// Every key of the motion's last animation (the one Untangle wrote): each trunk joint (hips to
// chest) turned at most 35 degrees from rest, the chest at most 75 degrees against the hips, and
// every joint's coordinates inside its limits.
void expect_human_motion(const std::string& file, const mesh::CharacterModel& model, const io::WriteStyle& style) {
  const io::Character m = load_ok(file);
  ASSERT_FALSE(m.animations.empty());
  const rig::KeyedMotion& keys = m.animations.back().keys;
  std::vector<int> trunk;
  for (const char* name : {"Spine", "Spine1", "Spine2"}) trunk.push_back(m.skeleton.find(testing::loaded_name(model, style, name)));
  double worst_joint = 0.0, worst_trunk = 0.0, worst_outside = 0.0;
  for (size_t k = 0; k < keys.times.size(); ++k) {
    Quat chain = Quat::Identity(), rest_chain = Quat::Identity();
    for (const int j : trunk) {
      ASSERT_GE(j, 0);
      worst_joint = std::max(worst_joint, rig::rotation_angle_between(m.skeleton.joint(j).rest, keys.rotation[k][j]));
      chain = chain * keys.rotation[k][j];
      rest_chain = rest_chain * m.skeleton.joint(j).rest;
    }
    worst_trunk = std::max(worst_trunk, rig::rotation_angle_between(rest_chain, chain));
    for (int j = 1; j < m.skeleton.joint_count(); ++j) {
      const Vec3 e = rig::coordinates_from_local_rotation(m.skeleton.joint(j), keys.rotation[k][j]);
      for (int a = 0; a < 3; ++a) {
        if (!m.skeleton.is_free(3 * j + a)) continue;
        const double out = std::max(m.skeleton.lower(3 * j + a) - e[a], e[a] - m.skeleton.upper(3 * j + a));
        if (out > worst_outside + 1e-9 && out > 0.01)
          std::printf("key %zu: %s axis %d = %.1f in [%.1f, %.1f]\n", k, m.skeleton.joint(j).name.c_str(), a, e[a] * kRadToDeg,
                      m.skeleton.lower(3 * j + a) * kRadToDeg, m.skeleton.upper(3 * j + a) * kRadToDeg);
        worst_outside = std::max(worst_outside, out);
      }
    }
  }
  EXPECT_LE(worst_joint * kRadToDeg, 35.0 + 0.5) << file;
  EXPECT_LE(worst_trunk * kRadToDeg, 75.0 + 0.5) << file;
  EXPECT_LE(worst_outside * kRadToDeg, 0.5) << file << ": a joint leaves its human range";
}

// Legal poses of a Mixamo-shaped rig with fingers, in every exporter's layout: unfolding keeps the trunk
// human, and interpolation works both ways; every written motion passes verify.
class RealRigPoses : public ::testing::TestWithParam<int> {};

TEST_P(RealRigPoses, UnfoldKeepsATrunkHumanAndInterpolationWorksBothWays) {
  const TempDir dir("real_poses");
  const Rig rig = fingered_rig(dir.path, testing::exporter_styles()[GetParam()].style);
  const mesh::CharacterModel& model = rig.model;
  const io::WriteStyle& style = rig.style;
  const io::Character& ch = rig.character;
  const rig::Body body = rig::build_body(ch.skeleton);
  const std::string folded = dir.path + "/folded.glb", hanging = dir.path + "/hanging.glb";
  for (const auto& [file, turns] : {std::pair{folded, arms_folded()}, std::pair{hanging, arms_hanging()}}) {
    const VecX q = posed(ch, model, style, turns);
    ASSERT_GT(solver::RepulsiveEnergy(ch.skeleton, body).evaluate(q).min_clearance, 0.003) << file;
    for (int k = 3; k < q.size(); ++k)
      if (ch.skeleton.joint(k / 3).has_limits) ASSERT_TRUE(q[k] >= ch.skeleton.lower(k) && q[k] <= ch.skeleton.upper(k)) << k;
    ASSERT_TRUE(io::save_pose(ch, q, file).is_ok());
    const std::string out = file + ".unfold.glb";
    const CliRun unfold = run_cli("unfold " + file + " -o " + out + " --json");
    ASSERT_EQ(unfold.exit_code, 0) << unfold.out << unfold.err;
    EXPECT_GT(unfold.summary.value("steps", 0), 1) << "unfold must move";
    EXPECT_EQ(run_cli("verify " + out).exit_code, 0);
    expect_human_motion(out, model, style);
  }
  for (const auto& [a, b] : {std::pair{folded, hanging}, std::pair{hanging, folded}}) {
    const std::string out = dir.path + "/interpolated.glb";
    const CliRun run = run_cli("interpolate " + a + " " + b + " -o " + out + " --json");
    ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
    EXPECT_EQ(run_cli("verify " + out).exit_code, 0);
    expect_human_motion(out, model, style);
  }
}
// Poses from real files are often outside the human limits (an elbow's carrying angle against a
// locked abduction axis): info says which joints, and unfolding still writes a verified motion.
TEST(RealRigPosesOutsideLimits, AreNotedAndStillUnfold) {
  const TempDir dir("outside_limits");
  const Rig rig = fingered_rig(dir.path, testing::blender_mixamo_style());
  const mesh::CharacterModel& model = rig.model;
  const io::WriteStyle& style = rig.style;
  const io::Character& ch = rig.character;
  std::vector<std::pair<std::string, Quat>> named;
  for (const auto& [n, q] : arms_folded()) named.push_back({testing::loaded_name(model, style, n), q});
  const VecX q = testing::turn_bones(ch.skeleton, ch.pose, named);  // not pulled into the limits
  const std::string pose = dir.path + "/outside.glb", out = dir.path + "/out.glb";
  ASSERT_TRUE(io::save_pose(ch, q, pose).is_ok());
  const CliRun info = run_cli("info " + pose);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const size_t note = info.out.find("joints outside their limits");
  ASSERT_NE(note, std::string::npos) << info.out;
  EXPECT_NE(info.out.find("LeftForeArm", note), std::string::npos) << info.out;
  EXPECT_EQ(run_cli("info " + dir.path + "/rig.glb").out.find("outside their limits"), std::string::npos);
  const CliRun unfold = run_cli("unfold " + pose + " -o " + out);
  ASSERT_EQ(unfold.exit_code, 0) << unfold.out << unfold.err;
  EXPECT_EQ(run_cli("verify " + out).exit_code, 0);
}

// export-vtk places the skin by glTF's rule too: on Blender's layout (the mesh node carries a
// 0.01 scale, a turn and a 3 m shift of its own) the exported surface wraps the exported capsules.
TEST(RealRigExport, VtkSurfaceWrapsTheCapsules) {
  const TempDir dir("real_vtk");
  const mesh::CharacterModel model = testing::real_rig_model({});
  const std::string rig = testing::write_rig(model, testing::blender_mixamo_style(), dir.path, "rig");
  const CliRun run = run_cli("export-vtk " + rig + " -o " + dir.path + "/vtk");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto capsules = mesh::read_vtp(dir.path + "/vtk/capsules_0000.vtp");
  auto surface = mesh::read_vtp(dir.path + "/vtk/surface_0000.vtp");
  ASSERT_TRUE(capsules.is_ok() && surface.is_ok());
  auto box = [](const std::vector<Vec3>& points) {
    Eigen::AlignedBox3d b;
    for (const Vec3& p : points) b.extend(p);
    return b;
  };
  const Eigen::AlignedBox3d c = box(capsules->first.points), sk = box(surface->first.points);
  EXPECT_LT((c.min() - sk.min()).cwiseAbs().maxCoeff(), 0.05);
  EXPECT_LT((c.max() - sk.max()).cwiseAbs().maxCoeff(), 0.05);
}

INSTANTIATE_TEST_SUITE_P(Exporters, RealRigPoses, ::testing::Range(0, static_cast<int>(testing::exporter_styles().size())),
                         [](const ::testing::TestParamInfo<int>& info) { return testing::exporter_styles()[info.param].name; });

// A walk cycle: arms hanging 10 degrees out, swinging against the legs; knees bending on the
// forward swing. Key k of `keys` at phase k / keys.
VecX walk_pose(const io::Character& ch, const mesh::CharacterModel& model, const io::WriteStyle& style, double phase) {
  const double s = std::sin(2.0 * kPi * phase);
  auto about = [](const Vec3& axis, double degrees) { return Quat(Eigen::AngleAxisd(degrees * kDegToRad, axis.normalized())); };
  const Vec3 x = Vec3::UnitX();
  // The arm hangs down and out, then swings about the body's left axis (forward is +z).
  const Quat left_hang = from_to(x, Vec3(std::sin(10 * kDegToRad), -std::cos(10 * kDegToRad), 0));
  const Quat right_hang = from_to(-x, Vec3(-std::sin(10 * kDegToRad), -std::cos(10 * kDegToRad), 0));
  return posed(ch, model, style,
               {{"LeftArm", about(x, 25 * s) * left_hang},
                {"RightArm", about(x, -25 * s) * right_hang},
                {"LeftUpLeg", about(x, -25 * s)},
                {"RightUpLeg", about(x, 25 * s)},
                {"LeftLeg", about(x, 25 * std::max(0.0, s)) * about(x, -25 * s)},
                {"RightLeg", about(x, 25 * std::max(0.0, -s)) * about(x, 25 * s)}});
}

// Smallest distance between the skin the left arm moves and the skin the trunk moves (metres).
double arm_to_trunk_skin(const io::Character& ch, const VecX& q, const mesh::CharacterModel& model, const io::WriteStyle& style) {
  const std::vector<Vec3> p = rig::skin_vertices(ch.skeleton, ch.skin, q);
  const int arm = ch.skeleton.find(testing::loaded_name(model, style, "LeftArm"));
  std::vector<int> trunk;
  for (const char* n : {"Hips", "Spine", "Spine1", "Spine2"}) trunk.push_back(ch.skeleton.find(testing::loaded_name(model, style, n)));
  auto owner = [&](size_t v) {
    int best = 0;
    for (int k = 1; k < 4; ++k) if (ch.skin.weights[v][k] > ch.skin.weights[v][best]) best = k;
    return ch.skin.joints[v][best];
  };
  std::vector<Vec3> a, b;
  for (size_t v = 0; v < p.size(); ++v) {
    const int j = owner(v);
    if (ch.skeleton.is_ancestor_or_self(arm, j) && j != arm) a.push_back(p[v]);  // below the shoulder joint
    if (std::find(trunk.begin(), trunk.end(), j) != trunk.end()) b.push_back(p[v]);
  }
  double least = 1e9;
  for (const Vec3& u : a)
    for (const Vec3& w : b) least = std::min(least, (u - w).norm());
  return least;
}

// A walk whose skin stays clear (the arm's skin at least 2 cm from the trunk's at every key) is
// not flagged by verify: the capsules are no fatter than the skin where it matters.
TEST(RealRigWalk, VerifyPassesAWalkCycleWhoseSkinStaysClear) {
  const TempDir dir("walk");
  const Rig rig = fingered_rig(dir.path, testing::blender_mixamo_style());
  const mesh::CharacterModel& model = rig.model;
  const io::WriteStyle& style = rig.style;
  const io::Character& ch = rig.character;
  rig::Motion walk;
  walk.fps = 8.0;
  for (int k = 0; k <= 8; ++k) {
    walk.frames.push_back(walk_pose(ch, model, style, k / 8.0));
    EXPECT_GT(arm_to_trunk_skin(ch, walk.frames.back(), model, style), 0.02) << "key " << k;
  }
  const std::string file = dir.path + "/walk.glb";
  ASSERT_TRUE(io::save_motion(ch, walk, "walk", file).is_ok());
  const CliRun verify = run_cli("verify " + file);
  EXPECT_EQ(verify.exit_code, 0) << verify.out << verify.err;
}

}  // namespace
}  // namespace untangle::test

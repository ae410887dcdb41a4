// untangle-cli end to end on characters shaped as real exporters write them (tests/support/
// real_rigs.h): a hand pushed into the chest is refused, never "unfolded" and called clear.
#include <gtest/gtest.h>

#include "cli/cli_runner.h"
#include "io/character.h"
#include "io/glb_edit.h"
#include "rig/body.h"
#include "solver/energy.h"
#include "support/real_rigs.h"

namespace untangle::test {
namespace {

Quat from_to(const Vec3& a, const Vec3& b) { return Quat::FromTwoVectors(a, b); }

// The left arm forward, the forearm folded back so that the hand sits inside the chest: the
// wrist 5 cm inside the chest's surface, the hand's capsule beyond it about 12 cm deep.
VecX hand_in_chest(const rig::Skeleton& s, const VecX& q, const mesh::CharacterModel& m, const io::WriteStyle& style) {
  const Vec3 d1 = Vec3(0, -0.3, 1).normalized();
  const Vec3 elbow = Vec3(0.19, 1.47, 0) + 0.28 * d1;
  const Vec3 d2 = (Vec3(0.02, 1.32, 0.02) - elbow).normalized();
  // Arm and forearm bones point along +x at rest (T-pose, left = +x).
  return testing::turn_bones(s, q, {{testing::loaded_name(m, style, "LeftArm"), from_to(Vec3::UnitX(), d1)},
                                    {testing::loaded_name(m, style, "LeftForeArm"), from_to(Vec3::UnitX(), d2)}});
}

class RealRigCli : public ::testing::TestWithParam<int> {};

TEST_P(RealRigCli, AHandInsideTheChestIsRefused) {
  const testing::ExporterStyle e = testing::exporter_styles()[GetParam()];
  const TempDir dir("hand_in_chest");
  testing::RealRigShape shape;
  shape.fingers = true;
  const mesh::CharacterModel model = testing::real_rig_model(shape);
  const std::string rig_file = testing::write_rig(model, e.style, dir.path, e.name);
  const io::Character ch = load_ok(rig_file);
  const VecX q = hand_in_chest(ch.skeleton, ch.pose, model, e.style);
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

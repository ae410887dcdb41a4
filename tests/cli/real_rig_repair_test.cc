// untangle-cli repair on characters shaped as real exporters write them (tests/support/real_rigs.h):
// a clip whose left hand swings from the T-pose into the chest and back comes back clear at every
// instant, turning no sharper than it did and without jitter it did not have, whatever the layout.
#include <gtest/gtest.h>

#include "cli/cli_runner.h"
#include "io/character.h"
#include "io/glb_edit.h"
#include "rig/motion.h"
#include "support/real_rigs.h"

namespace untangle::test {
namespace {

class RealRigRepair : public ::testing::TestWithParam<int> {};

TEST_P(RealRigRepair, AHandSwungThroughTheChestIsRepairedAsSmoothAsItWas) {
  const testing::ExporterStyle e = testing::exporter_styles()[GetParam()];
  const TempDir dir("real_repair");
  const mesh::CharacterModel model = testing::fingered_rig_model();
  const io::Character ch = load_ok(testing::write_rig(model, e.style, dir.path, e.name));
  rig::Motion swing;
  swing.fps = 1.0;
  swing.frames = {ch.pose, testing::hand_in_chest(ch.skeleton, ch.pose, model, e.style), ch.pose};
  const std::string clip = dir.path + "/swing.glb", fixed = dir.path + "/fixed.glb";
  ASSERT_TRUE(io::save_motion(ch, swing, "swing", clip).is_ok());
  ASSERT_EQ(run_cli("verify " + clip).exit_code, 1) << "the swing must penetrate";

  const CliRun repair = run_cli("repair " + clip + " -o " + fixed + " --json");
  ASSERT_EQ(repair.exit_code, 0) << repair.out << repair.err;
  const nlohmann::json& spans = repair.summary["animations"][0]["spans"];
  ASSERT_FALSE(spans.empty());
  for (const nlohmann::json& span : spans) {
    EXPECT_TRUE(span["fixed"].get<bool>());
    EXPECT_LE(span["sharpest_corner_after"].get<double>(), span["sharpest_corner_before"].get<double>() + 1e-9)
        << e.name << ": the repair turns sharper than the clip";
    EXPECT_LE(span["jitter_after"].get<int>(), span["jitter_before"].get<int>()) << e.name << ": the repair adds jitter";
    RecordProperty("sharpest_corner_rad_s", std::to_string(span["sharpest_corner_before"].get<double>()) + " -> " +
                                                std::to_string(span["sharpest_corner_after"].get<double>()));
    RecordProperty("jitter", std::to_string(span["jitter_before"].get<int>()) + " -> " +
                                 std::to_string(span["jitter_after"].get<int>()));
    RecordProperty("back_and_forth_rad_s", std::to_string(span["back_and_forth_before"].get<double>()) + " -> " +
                                               std::to_string(span["back_and_forth_after"].get<double>()));
  }
  EXPECT_EQ(run_cli("verify " + fixed).exit_code, 0);
}

INSTANTIATE_TEST_SUITE_P(Exporters, RealRigRepair, ::testing::Range(0, static_cast<int>(testing::exporter_styles().size())),
                         [](const ::testing::TestParamInfo<int>& info) { return testing::exporter_styles()[info.param].name; });

}  // namespace
}  // namespace untangle::test

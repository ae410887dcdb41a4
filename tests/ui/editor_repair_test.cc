// Repair mode in the editor: a clip's penetrating spans, Repair on the worker with the UI never
// waiting, the repaired clip beside its original (ghost) with its report, and its export.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "io/character.h"
#include "solver/certify.h"
#include "ui/editor_fixture.h"

namespace untangle::ui::testing {
namespace {

constexpr double kSlerpFps = 1.0;  // two keys one second apart: the benchmark slerp (repair_cli_test)
constexpr double kRepairSeconds = 300.0;  // a generous bound, not a timing: a hung worker fails

class EditorRepair : public EditorFixture {
 protected:
  // The per-joint slerp between the two postures of benchmark pair 4, opened in the editor: the
  // pair whose repair is the quickest (about 2 s, against 12 s for pair 0, whose repair under the
  // sanitizers beside other tests ran past kRepairSeconds), since these tests are about the
  // editor's flow; the repair itself is tested on every pair (repair_cli_test).
  void open_slerp() {
    const StatusOr<io::Character> a = io::load_character(UNTANGLE_BENCH_DIR "/pairs/pose_008.glb");
    const StatusOr<io::Character> b = io::load_character(UNTANGLE_BENCH_DIR "/pairs/pose_009.glb");
    ASSERT_TRUE(a.is_ok() && b.is_ok());
    rig::Motion slerp;
    slerp.fps = kSlerpFps;
    slerp.frames = {a->pose, b->pose};
    file_ = (dir_ / "slerp.glb").string();
    ASSERT_TRUE(io::save_motion(*a, slerp, "slerp", file_).is_ok());
    const Status s = editor_->open(file_);
    ASSERT_TRUE(s.is_ok()) << s.message();
    ASSERT_EQ(editor_->timeline().clips().size(), 1u);
  }
  // Frames as the UI runs them until the repair is fetched.
  void repair_until_done() {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kRepairSeconds);
    while (editor_->repairing() && std::chrono::steady_clock::now() < deadline) {
      editor_->update(1.0 / 60.0);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    editor_->update(1.0 / 60.0);
  }
  std::string file_;
};

TEST_F(EditorRepair, FindsSpansRepairsAndShowsTheOriginalAsAGhost) {
  open_slerp();
  const std::vector<runtime::PenetratingSpan> spans = editor_->shown_spans();
  ASSERT_FALSE(spans.empty()) << "the slerp penetrates";
  for (const runtime::PenetratingSpan& s : spans) {
    EXPECT_LE(s.t0, s.t1);
    EXPECT_FALSE(s.pairs.empty());
  }
  EXPECT_TRUE(editor_->can_repair());
  EXPECT_EQ(editor_->ghost_pose(), nullptr) << "no ghost before a repair";

  editor_->start_repair(2.0);
  EXPECT_TRUE(editor_->repairing()) << "start_repair returns before the repair is done";
  repair_until_done();
  ASSERT_FALSE(editor_->repairing());

  const Timeline& t = editor_->timeline();
  ASSERT_EQ(t.clips().size(), 2u);
  EXPECT_EQ(t.current(), 1);
  EXPECT_EQ(t.clips()[1].name, "slerp (repaired)");
  EXPECT_EQ(editor_->view(), View::kMotion);
  EXPECT_TRUE(editor_->shown_spans().empty()) << "the repaired clip penetrates at no frame";
  EXPECT_FALSE(editor_->can_repair()) << "a repaired clip is not repaired again";

  const Editor::RepairReport* report = editor_->repair_report();
  ASSERT_NE(report, nullptr);
  EXPECT_TRUE(report->clean);
  ASSERT_FALSE(report->spans.empty());
  ASSERT_EQ(report->pair_names.size(), report->spans.size());
  for (size_t i = 0; i < report->spans.size(); ++i) {
    EXPECT_TRUE(report->spans[i].fixed);
    EXPECT_FALSE(report->pair_names[i].empty());
    EXPECT_GT(report->spans[i].max_joint_change, 0.0);
  }

  // The ghost is the original at the frame shown.
  editor_->scrub(0.5 * t.motion().duration());
  const VecX* ghost = editor_->ghost_pose();
  ASSERT_NE(ghost, nullptr);
  EXPECT_TRUE(ghost->isApprox(t.clips()[0].motion.frames[t.frame()]));
  EXPECT_GT((*ghost - editor_->shown_pose()).norm(), 0.0) << "the repair changed the middle of the clip";

  // Back on the original: its spans come back, and no ghost or report is shown.
  editor_->show_clip(0);
  EXPECT_FALSE(editor_->shown_spans().empty());
  EXPECT_EQ(editor_->repair_report(), nullptr);
  EXPECT_EQ(editor_->ghost_pose(), nullptr);
}

TEST_F(EditorRepair, ExportWritesTheRepairedClipUnderItsOwnNameAndItVerifies) {
  open_slerp();
  editor_->start_repair(2.0);
  repair_until_done();
  ASSERT_EQ(editor_->timeline().current(), 1);
  EXPECT_TRUE(editor_->motion_unexported());
  const std::string out = (dir_ / "fixed.glb").string();
  const Status s = editor_->export_motion(out);
  ASSERT_TRUE(s.is_ok()) << s.message();
  EXPECT_FALSE(editor_->motion_unexported());

  const StatusOr<io::Character> fixed = io::load_character(out);
  ASSERT_TRUE(fixed.is_ok()) << fixed.status().message();
  ASSERT_EQ(fixed->animations.size(), 1u);
  EXPECT_EQ(fixed->animations[0].name, "slerp");
  const solver::MotionCheck check =
      solver::check_keyed_motion(fixed->skeleton, editor_->body(), fixed->animations[0].keys);
  EXPECT_TRUE(check.decided());
  EXPECT_TRUE(check.intersection_free) << "min clearance " << check.min_clearance;
  const io::Character& original = editor_->character();
  EXPECT_EQ(fixed->animations[0].keys.times.front(), original.animations[0].keys.times.front());
  EXPECT_EQ(fixed->animations[0].keys.times.back(), original.animations[0].keys.times.back());
}

TEST_F(EditorRepair, RepairRefusesAPoseWithoutAnimationAndOpeningAnotherFileForgetsTheReport) {
  // The fixture's file is a pose: nothing to repair.
  EXPECT_FALSE(editor_->can_repair());
  editor_->start_repair(2.0);
  EXPECT_FALSE(editor_->repairing());
  EXPECT_FALSE(editor_->messages().empty());

  open_slerp();
  editor_->start_repair(2.0);
  editor_->cancel_repair();  // stops before its next round; what it has still comes back
  repair_until_done();
  ASSERT_FALSE(editor_->repairing());
  ASSERT_TRUE(editor_->open(kBenchPose).is_ok());
  EXPECT_EQ(editor_->repair_report(), nullptr);
  EXPECT_TRUE(editor_->shown_spans().empty());
}

}  // namespace
}  // namespace untangle::ui::testing

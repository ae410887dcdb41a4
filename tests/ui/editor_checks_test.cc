// What the editor says before work is lost or a pose is refused: touching pairs named (Play, Set
// A/B refuse them), the questions before Open/Reset/mode switch/Quit, Save As retargeting the
// document, an autosave restore keeping its file, motion files on the timeline, slots kept across
// files of one character, and Untangle stopping at its margin.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "rig/forward_kinematics.h"
#include "ui/editor.h"
#include "ui/editor_fixture.h"

namespace untangle::ui {
namespace {

namespace fs = std::filesystem;
const char* const kPose = testing::kBenchPose;
const char* kOtherPose = UNTANGLE_BENCH_DIR "/unfold/pose_001.glb";

class EditorChecksTest : public testing::EditorFixture {
 protected:
  // Ctrl-drags the left hand into the chest: a pose with a touching pair.
  void push_hand_into_chest() {
    editor_->select(joint("LeftHand"));
    editor_->begin_drag();
    for (int frame = 0; frame < 40; ++frame) editor_->drag_to(position(joint("Chest")), true);
    editor_->end_drag();
    ASSERT_FALSE(editor_->touching().empty());
  }
  // A short computed motion on the timeline, as a finished run leaves it.
  void put_motion() {
    VecX moved = editor_->pose();
    moved[3 * joint("LeftArm") + 2] += 0.2;
    editor_->timeline().add_clip({"computed: unfold", rig::Motion{30.0, {editor_->pose(), moved}}, true});
  }
};

TEST_F(EditorChecksTest, ATouchingPoseIsNamedAndRefusedByPlayAndTheSlots) {
  EXPECT_TRUE(editor_->touching().empty());
  EXPECT_EQ(editor_->touching_warning(), "");
  push_hand_into_chest();
  const TouchingPair first = editor_->touching().front();
  EXPECT_LE(first.clearance, 0.0);
  const std::string warning = editor_->touching_warning();
  EXPECT_NE(warning.find(first.names), std::string::npos) << warning;
  EXPECT_NE(warning.find("Ctrl"), std::string::npos) << "it says how to get out: " << warning;
  EXPECT_NE(warning.find("Undo"), std::string::npos) << warning;

  editor_->messages().clear();
  editor_->solve();
  EXPECT_EQ(editor_->view(), View::kEdit) << "Play refuses a touching pose";
  ASSERT_EQ(editor_->messages().size(), 1u);
  EXPECT_NE(editor_->messages()[0].find(first.names), std::string::npos) << editor_->messages()[0];
  EXPECT_FALSE(editor_->set_slot(1));
  EXPECT_FALSE(editor_->has_slot(1));
  EXPECT_NE(editor_->messages().back().find("Set B"), std::string::npos);

  // Undo gets out, and then everything is allowed again.
  editor_->undo();
  EXPECT_TRUE(editor_->touching().empty());
  EXPECT_TRUE(editor_->set_slot(1));
}

TEST_F(EditorChecksTest, SeparateClearsATouchingPoseInOneUndoStep) {
  push_hand_into_chest();
  const VecX touching = editor_->pose();
  EXPECT_NE(editor_->touching_warning().find("Separate"), std::string::npos);
  EXPECT_TRUE(editor_->separate()) << (editor_->messages().empty() ? "" : editor_->messages().back());
  EXPECT_TRUE(editor_->touching().empty());
  double clearance = 0.0;
  editor_->energy_of(editor_->pose(), &clearance);
  EXPECT_GT(clearance, 0.0);
  editor_->undo();
  EXPECT_EQ(editor_->pose(), touching);
}

TEST_F(EditorChecksTest, ACollisionAwareDragFromATouchingPoseSaysWhyItCannotMove) {
  push_hand_into_chest();
  const VecX stuck = editor_->pose();
  editor_->begin_drag();
  editor_->drag_to(position(joint("LeftHand")) + Vec3(0.0, 0.0, -0.3), false);
  ASSERT_EQ(editor_->pose(), stuck) << "certified steps cannot start from a touching pose";
  EXPECT_NE(editor_->drag_note().find("already touch"), std::string::npos) << editor_->drag_note();
  EXPECT_NE(editor_->drag_note().find("Ctrl"), std::string::npos) << editor_->drag_note();
  editor_->end_drag();
  EXPECT_EQ(editor_->drag_note(), "");
}

TEST_F(EditorChecksTest, ActionsThatLoseWorkAskAndSayWhat) {
  for (Action a : {Action::kOpen, Action::kReset, Action::kSwitchMode, Action::kQuit})
    EXPECT_EQ(editor_->needs_confirmation(a), "") << "nothing to lose yet";
  editor_->toggle_pin(joint("RightFoot"));
  EXPECT_NE(editor_->needs_confirmation(Action::kOpen).find("not saved"), std::string::npos);
  EXPECT_NE(editor_->needs_confirmation(Action::kQuit).find("not saved"), std::string::npos);
  EXPECT_EQ(editor_->needs_confirmation(Action::kReset), "") << "Reset keeps the edits";
  put_motion();
  EXPECT_TRUE(editor_->motion_unexported());
  EXPECT_NE(editor_->needs_confirmation(Action::kReset).find("motion"), std::string::npos);
  EXPECT_NE(editor_->needs_confirmation(Action::kSwitchMode).find("motion"), std::string::npos);
  ASSERT_TRUE(editor_->export_motion((dir_ / "m.glb").string()).is_ok());
  EXPECT_FALSE(editor_->motion_unexported());
  EXPECT_EQ(editor_->needs_confirmation(Action::kReset), "");
  // Reset drops the motion, the plots and the stop reason.
  editor_->reset();
  EXPECT_TRUE(editor_->timeline().clips().empty());
  EXPECT_TRUE(editor_->samples().empty());
  EXPECT_EQ(editor_->snapshot().status, "");
}

TEST_F(EditorChecksTest, SaveAsMakesTheSavedFileTheDocument) {
  editor_->toggle_pin(joint("RightFoot"));
  const std::string out = (dir_ / "mine.glb").string();
  EXPECT_NE(editor_->quick_save_path(), kPose) << "never overwrites the opened file unasked";
  ASSERT_TRUE(editor_->save_pose(out).is_ok());
  EXPECT_EQ(editor_->path(), out);
  EXPECT_EQ(editor_->window_title(), "mine.glb - Untangle");
  EXPECT_EQ(editor_->quick_save_path(), out);
}

TEST_F(EditorChecksTest, AnAutosaveRestoreKeepsTheOriginalPath) {
  editor_->toggle_pin(joint("RightFoot"));
  editor_->autosave_now();
  Editor next(dir_.string());
  ASSERT_TRUE(next.restore_autosave().is_ok());
  EXPECT_EQ(fs::path(next.path()).filename(), fs::path(kPose).filename());
  EXPECT_EQ(next.window_title(), fs::path(kPose).filename().string() + "* - Untangle");
}

TEST_F(EditorChecksTest, AMotionFileOpensWithItsClipsOnTheTimeline) {
  put_motion();
  const std::string motion = (dir_ / "motion.glb").string();
  ASSERT_TRUE(editor_->export_motion(motion).is_ok());
  ASSERT_TRUE(editor_->open(motion).is_ok());
  ASSERT_FALSE(editor_->timeline().clips().empty());
  EXPECT_EQ(editor_->view(), View::kMotion);
  const Timeline& t = editor_->timeline();
  EXPECT_GE(t.motion().frames.size(), 2u);
  EXPECT_FALSE(t.playing) << "it opens paused at frame 0";
  const VecX first = editor_->shown_pose();
  editor_->play();  // Space
  EXPECT_TRUE(t.playing);
  editor_->play();
  EXPECT_FALSE(t.playing);
  editor_->step_frames(1);  // Right
  EXPECT_EQ(t.frame(), 1);
  EXPECT_FALSE(editor_->shown_pose().isApprox(first));
  EXPECT_FALSE(editor_->motion_unexported()) << "a file's own clips are not work to lose";
}

TEST_F(EditorChecksTest, SlotsSurviveAnotherFileOfTheSameCharacter) {
  ASSERT_TRUE(editor_->set_slot(0));
  const VecX a = editor_->slot(0);
  ASSERT_TRUE(editor_->open(kOtherPose).is_ok());
  ASSERT_TRUE(editor_->has_slot(0));
  EXPECT_TRUE(editor_->slot(0).isApprox(a));
  ASSERT_TRUE(editor_->set_slot(1));
  EXPECT_FALSE(editor_->slot(1).isApprox(a));
}

TEST_F(EditorChecksTest, UntangleStopsAtTheMarginAndSaysSo) {
  editor_->set_reach(Reach::kUntangle);
  editor_->set_untangle_margin_mm(25.0);
  editor_->set_steps_per_frame(50);
  editor_->solve();
  run_until_done(60.0);
  ASSERT_EQ(editor_->view(), View::kMotion) << editor_->snapshot().status;
  EXPECT_NE(editor_->snapshot().status.find("clear by at least 25 mm"), std::string::npos) << editor_->snapshot().status;
  double clearance = 0.0;
  editor_->energy_of(editor_->timeline().motion().frames.back(), &clearance);
  EXPECT_GE(clearance, 0.025 - 1e-3);  // the smoothed motion ends on the run's last pose, within rounding
}

TEST_F(EditorChecksTest, TheReachAndMarginAreRememberedForTheNextSession) {
  EXPECT_EQ(editor_->reach(), Reach::kUnfoldFully) << "the paper's behaviour until the user chooses";
  editor_->set_reach(Reach::kUntangle);
  editor_->set_untangle_margin_mm(35.0);
  Editor next(dir_.string());
  EXPECT_EQ(next.reach(), Reach::kUntangle);
  EXPECT_DOUBLE_EQ(next.untangle_margin_mm(), 35.0);
  std::ofstream(dir_ / "settings.txt") << "reach sideways\nmargin_mm lots\n";
  Editor damaged(dir_.string());
  EXPECT_EQ(damaged.reach(), Reach::kUnfoldFully);
  EXPECT_DOUBLE_EQ(damaged.untangle_margin_mm(), 20.0);
}

TEST_F(EditorChecksTest, UntangleTheSelectionOnlyHoldsTheRestStill) {
  const int arm = joint("LeftArm");
  editor_->select(arm);
  editor_->set_selection_only(true);
  editor_->set_steps_per_frame(50);
  const VecX start = editor_->pose();
  editor_->solve();
  run_until_done(60.0);
  ASSERT_NE(editor_->view(), View::kSolving);
  const VecX& end = editor_->snapshot().pose;
  ASSERT_EQ(end.size(), start.size());
  EXPECT_GT((end - start).norm(), 1e-3) << "the selected arm unfolds: " << editor_->snapshot().status;
  const rig::Skeleton& skeleton = editor_->character().skeleton;
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    bool below = false;
    for (int k = j; k >= 0 && !below; k = skeleton.joint(k).parent) below = k == arm;
    if (!below)
      for (int a = 0; a < 3; ++a) EXPECT_EQ(end[3 * j + a], start[3 * j + a]) << skeleton.joint(j).name;
  }
}

}  // namespace
}  // namespace untangle::ui

// The editor's logic without a window: open, select, drag IK (collision-aware and not), pins,
// undo/redo, a live unfold run to the end, the motion export, and a bad file keeping what was open.
#include "ui/editor.h"

#include "ui/editor_fixture.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "rig/forward_kinematics.h"

namespace untangle::ui {
namespace {

namespace fs = std::filesystem;
const char* const kPose = testing::kBenchPose;

using EditorTest = testing::EditorFixture;

TEST_F(EditorTest, DragMovesTheJointTowardTheTargetWithoutTouching) {
  const int hand = joint("LeftHand");
  ASSERT_GT(hand, 0);
  editor_->select(hand);
  const Vec3 start = position(hand);
  const Vec3 target = start + Vec3(0.0, 0.15, 0.10);
  editor_->begin_drag();
  for (int frame = 0; frame < 20; ++frame) editor_->drag_to(target, false);
  editor_->end_drag();
  EXPECT_LT((position(hand) - target).norm(), (start - target).norm() * 0.5);
  double clearance = 0.0;
  editor_->energy_of(editor_->pose(), &clearance);
  EXPECT_GT(clearance, 0.0) << "a collision-aware drag must never make limbs touch";
  EXPECT_TRUE(editor_->dirty());
  EXPECT_TRUE(editor_->can_undo());
}

TEST_F(EditorTest, CollisionAwareDragStopsShortOfAnotherLimbPassThroughDoesNot) {
  // Drag the left hand straight through the chest: certified steps must keep it outside.
  const int hand = joint("LeftHand"), chest = joint("Chest");
  ASSERT_GT(hand, 0);
  ASSERT_GT(chest, 0);
  const VecX start = editor_->pose();
  editor_->select(hand);
  editor_->begin_drag();
  for (int frame = 0; frame < 40; ++frame) editor_->drag_to(position(chest), false);
  editor_->end_drag();
  double clearance = 0.0;
  editor_->energy_of(editor_->pose(), &clearance);
  EXPECT_GT(clearance, 0.0);

  editor_->set_pose(start);
  editor_->begin_drag();
  for (int frame = 0; frame < 40; ++frame) editor_->drag_to(position(chest), true);
  editor_->end_drag();
  editor_->energy_of(editor_->pose(), &clearance);
  EXPECT_LE(clearance, 0.0) << "pass-through dragging puts the hand into the chest";
}

TEST_F(EditorTest, TheTitleNamesTheFileAndMarksUnsavedEdits) {
  const std::string name = fs::path(kPose).filename().string();
  EXPECT_EQ(editor_->window_title(), name + " - Untangle");
  editor_->toggle_pin(joint("RightFoot"));
  EXPECT_EQ(editor_->window_title(), name + "* - Untangle");
  EXPECT_EQ(Editor(dir_.string()).window_title(), "Untangle");
}

TEST_F(EditorTest, PinsHoldWhileDraggingAndUndoRedoRestoresEveryEdit) {
  const VecX original = editor_->pose();
  const int elbow = joint("LeftForeArm"), hand = joint("LeftHand"), foot = joint("RightFoot");
  editor_->toggle_pin(foot);
  ASSERT_TRUE(editor_->is_pinned(foot));
  const Vec3 foot_at = position(foot);
  editor_->select(elbow);
  editor_->begin_drag();
  for (int frame = 0; frame < 10; ++frame) editor_->drag_to(position(elbow) + Vec3(0, 0.05, 0), false);
  editor_->end_drag();
  EXPECT_LT((position(foot) - foot_at).norm(), 0.005);
  const VecX dragged = editor_->pose();
  EXPECT_GT((dragged - original).norm(), 1e-3);
  editor_->select(hand);
  // Some axes of the hand are locked or at a limit: turn the first one that moves.
  for (int a = 0; a < 3 && editor_->pose().isApprox(dragged); ++a)
    for (double turn : {0.1, -0.1})
      if (editor_->pose().isApprox(dragged)) editor_->rotate_selected(a, turn);
  ASSERT_FALSE(editor_->pose().isApprox(dragged));

  editor_->undo();  // the rotation
  EXPECT_TRUE(editor_->pose().isApprox(dragged));
  editor_->undo();  // the drag
  EXPECT_TRUE(editor_->pose().isApprox(original));
  EXPECT_TRUE(editor_->is_pinned(foot));
  editor_->undo();  // the pin
  EXPECT_FALSE(editor_->is_pinned(foot));
  EXPECT_FALSE(editor_->can_undo());
  editor_->redo();
  editor_->redo();
  EXPECT_TRUE(editor_->pose().isApprox(dragged));
  EXPECT_TRUE(editor_->is_pinned(foot));
}

TEST(UndoStackTest, HistoryIsBounded) {
  UndoStack stack(5);
  for (int i = 0; i < 20; ++i) stack.push({VecX::Constant(1, i), {}});
  EXPECT_EQ(stack.undo_size(), 5u);
  EXPECT_EQ(stack.undo({VecX::Constant(1, 20), {}})->pose[0], 19);
}

TEST_F(EditorTest, PlayUnfoldsLiveThenTheMotionPlaysAndExports) {
  const double start_energy = editor_->energy_of(editor_->pose());
  editor_->play();
  EXPECT_EQ(editor_->view(), View::kSolving);
  run_until_done(60.0);
  ASSERT_EQ(editor_->view(), View::kMotion) << editor_->snapshot().status;
  EXPECT_EQ(editor_->snapshot().state, runtime::RunState::kFinished);
  EXPECT_FALSE(editor_->samples().empty());
  const Timeline& t = editor_->timeline();
  ASSERT_FALSE(t.empty());
  EXPECT_TRUE(t.motion().frames.front().isApprox(editor_->pose())) << "the motion starts at the pose";
  EXPECT_LT(editor_->energy_of(t.motion().frames.back()), start_energy);
  editor_->timeline().set_time(1e9);
  EXPECT_EQ(t.frame(), int(t.motion().frames.size()) - 1);

  const std::string out = (dir_ / "motion.glb").string();
  Status s = editor_->export_motion(out);
  ASSERT_TRUE(s.is_ok()) << s.message();
  EXPECT_TRUE(fs::exists(out));
}

TEST_F(EditorTest, EditingDuringARunCancelsIt) {
  editor_->play();
  editor_->update(0.016);
  editor_->set_pose(editor_->pose());
  EXPECT_EQ(editor_->view(), View::kEdit);
}

TEST_F(EditorTest, ABadFileNamesTheProblemAndKeepsWhatWasOpen) {
  const std::string bad = (dir_ / "not_gltf.glb").string();
  { std::FILE* f = std::fopen(bad.c_str(), "w"); std::fputs("hello", f); std::fclose(f); }
  const std::string before = editor_->path();
  Status s = editor_->open(bad);
  EXPECT_FALSE(s.is_ok());
  EXPECT_NE(s.message().find("not_gltf.glb"), std::string::npos) << s.message();
  EXPECT_EQ(editor_->path(), before);
  EXPECT_TRUE(editor_->has_character());
}

TEST_F(EditorTest, AutosaveIsOfferedAndRestoresThePose) {
  const int hand = joint("LeftHand");
  editor_->select(hand);
  for (int a = 0; a < 3; ++a) editor_->rotate_selected(a, 0.2);
  const VecX edited = editor_->pose();
  editor_->autosave_now();
  Editor next(dir_.string());
  ASSERT_TRUE(next.autosave_available());
  Status s = next.restore_autosave();
  ASSERT_TRUE(s.is_ok()) << s.message();
  EXPECT_TRUE(next.pose().isApprox(edited, 1e-6));
  EXPECT_TRUE(next.dirty());
  EXPECT_FALSE(next.recent_files().empty());
}

}  // namespace
}  // namespace untangle::ui

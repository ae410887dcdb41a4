// The editor driven through ImGui's input, headless (OSMesa), as a user would: click a joint,
// drag it, undo with Ctrl+Z, click Play, run frames; then what the solver and the pose became.
// A second test: the frame loop never waits on the solver (fetch under a lock only copies).
#include "app/editor_app.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "app/run.h"
#include "render/osmesa_context.h"
#include "rig/forward_kinematics.h"
#include "ui/keys.h"

#include "solver/pose_drag.h"

namespace untangle::app {
namespace {

namespace fs = std::filesystem;
constexpr int kWidth = 960, kHeight = 640;

class ScriptedUiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto context = render::OsmesaContext::create(kWidth, kHeight);
    if (!context.is_ok()) GTEST_SKIP() << "No OSMesa context: " << context.status().message();
    context_ = std::move(*context);
    ASSERT_TRUE(render::load_gl_api(&render::OsmesaContext::get_proc, gl_).is_ok());
    dir_ = fs::temp_directory_path() / ("untangle_ui_test_" + std::to_string(::getpid()));
    auto app = EditorApp::create(gl_, dir_.string());
    ASSERT_TRUE(app.is_ok()) << app.status().message();
    app_ = std::move(*app);
    map_keys_like_glfw();
    ASSERT_TRUE(app_->open(UNTANGLE_BENCH_DIR "/unfold/pose_000.glb").is_ok());
    frame();
    frame();
  }
  void TearDown() override {
    app_.reset();
    context_.reset();
    fs::remove_all(dir_);
  }
  void frame() {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(kWidth, kHeight);
    io.DeltaTime = 1.0f / 60.0f;
    app_->frame(kWidth, kHeight, 1.0 / 60.0);
  }
  void mouse(double x, double y, bool down) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(float(x), float(y));
    io.MouseDown[0] = down;
    frame();
  }
  void click(double x, double y) {
    mouse(x, y, false);
    mouse(x, y, true);
    mouse(x, y, false);
  }
  void press(int key, bool ctrl = false) {
    ImGuiIO& io = ImGui::GetIO();
    io.KeyCtrl = ctrl;
    io.KeysDown[key] = true;
    frame();
    io.KeysDown[key] = false;
    io.KeyCtrl = false;
    frame();
  }
  Vec3 joint_position(int j) {
    const ui::Editor& e = app_->editor();
    return rig::joint_positions(e.character().skeleton, e.pose())[j];
  }
  Eigen::Vector2d pixel_of(int j) {
    return render::project_to_pixel(app_->viewport().camera, kWidth, kHeight, joint_position(j));
  }

  render::GlApi gl_;
  std::unique_ptr<render::OsmesaContext> context_;
  std::unique_ptr<EditorApp> app_;
  fs::path dir_;
};

TEST_F(ScriptedUiTest, SelectDragUndoThenPlayUnfolds) {
  ui::Editor& editor = app_->editor();
  const int hand = editor.character().skeleton.find("LeftHand");
  ASSERT_GT(hand, 0);
  const VecX start = editor.pose();
  const double start_energy = editor.energy_of(start);

  // Select: a click on the joint's dot.
  const Eigen::Vector2d at = pixel_of(hand);
  ASSERT_GT(at.x(), 320);  // in the free part of the viewport, clear of the panels
  ASSERT_LT(at.x(), kWidth - 300);
  mouse(at.x(), at.y(), false);
  mouse(at.x(), at.y(), true);
  EXPECT_EQ(editor.selected(), hand);
  EXPECT_TRUE(editor.dragging());
  // Drag 40 px up over ten frames, then release.
  const Vec3 before = joint_position(hand);
  for (int i = 1; i <= 10; ++i) mouse(at.x(), at.y() - 4.0 * i, true);
  mouse(at.x(), at.y() - 40.0, false);
  EXPECT_FALSE(editor.dragging());
  const Vec3 after = joint_position(hand);
  EXPECT_GT(after.y() - before.y(), 0.03) << "the hand follows the cursor up";
  double clearance = 0.0;
  editor.energy_of(editor.pose(), &clearance);
  EXPECT_GT(clearance, 0.0);
  EXPECT_TRUE(editor.dirty());

  // Ctrl+Z restores the pose from before the drag; Ctrl+Shift+Z brings the drag back.
  ImGuiIO& io = ImGui::GetIO();
  const VecX dragged = editor.pose();
  io.KeyCtrl = true;
  io.KeysDown[ui::keys::kZ] = true;
  frame();
  io.KeysDown[ui::keys::kZ] = false;
  frame();
  EXPECT_TRUE(editor.pose().isApprox(start));
  io.KeyShift = true;
  io.KeysDown[ui::keys::kZ] = true;
  frame();
  io.KeysDown[ui::keys::kZ] = false;
  io.KeyCtrl = io.KeyShift = false;
  frame();
  EXPECT_TRUE(editor.pose().isApprox(dragged));

  // Play: a click on the button, then frames until the run has become a motion.
  click(app_->panels().play_button_x, app_->panels().play_button_y);
  EXPECT_EQ(editor.view(), ui::View::kSolving);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (editor.view() == ui::View::kSolving && std::chrono::steady_clock::now() < deadline) frame();
  ASSERT_EQ(editor.view(), ui::View::kMotion) << editor.snapshot().status;
  EXPECT_EQ(editor.snapshot().state, runtime::RunState::kFinished);
  EXPECT_GT(editor.snapshot().step, 10);
  EXPECT_FALSE(editor.samples().empty());
  const rig::Motion& motion = editor.timeline().motion();
  EXPECT_TRUE(motion.frames.front().isApprox(dragged)) << "the run starts from the dragged pose";
  EXPECT_LT(editor.energy_of(motion.frames.back()), start_energy);
  EXPECT_TRUE(editor.timeline().playing);

  // Closing with unsaved changes asks first; the dialog's "Quit without saving" then quits.
  ASSERT_TRUE(editor.dirty());
  app_->panels().request_close(editor);
  frame();
  EXPECT_FALSE(app_->panels().quit());
}

// Select is select: a press held still on a joint selects it and changes nothing; a drag moves the
// limb (hand -> shoulder) and holds the rest of the body still.
TEST_F(ScriptedUiTest, AClickSelectsWithoutMovingAndADragMovesOnlyTheLimb) {
  ui::Editor& editor = app_->editor();
  const rig::Skeleton& skeleton = editor.character().skeleton;
  const int hand = skeleton.find("LeftHand");
  ASSERT_GT(hand, 0);
  const VecX start = editor.pose();
  const Eigen::Vector2d at = pixel_of(hand);
  mouse(at.x(), at.y(), false);
  for (int i = 0; i < 8; ++i) mouse(at.x() + (i % 2), at.y(), true);  // held, a pixel of jitter
  mouse(at.x(), at.y(), false);
  EXPECT_EQ(editor.selected(), hand);
  EXPECT_EQ(editor.pose(), start) << "a click must not move any limb";
  EXPECT_FALSE(editor.dirty());

  mouse(at.x(), at.y(), true);
  for (int i = 1; i <= 10; ++i) mouse(at.x(), at.y() - 4.0 * i, true);
  mouse(at.x(), at.y() - 40.0, false);
  const std::vector<int> chain = solver::drag_chain(skeleton, hand, solver::DragOptions::kLimbChain);
  ASSERT_FALSE(chain.empty());
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const bool in_chain = std::find(chain.begin(), chain.end(), j) != chain.end();
    if (!in_chain) EXPECT_EQ(editor.pose().segment<3>(3 * j), start.segment<3>(3 * j)) << skeleton.joint(j).name;
  }
  EXPECT_NE(editor.pose(), start);
}

TEST_F(ScriptedUiTest, HoveringARingHighlightsItAndDraggingItTurnsThatCoordinate) {
  ui::Editor& editor = app_->editor();
  const rig::Skeleton& skeleton = editor.character().skeleton;
  const int arm = skeleton.find("LeftArm");
  ASSERT_GT(arm, 0);
  mouse(5, kHeight / 2, false);  // away from everything
  editor.select(arm);
  frame();
  EXPECT_EQ(app_->viewport().hovered_ring(), -1);
  const ui::RotateGizmo gizmo = app_->viewport().gizmo();
  const VecX start = editor.pose();
  // The first free coordinate with a ring point clear of the others and of the panels, and room
  // to turn 20 degrees one way or the other.
  for (int a = 0; a < 3; ++a) {
    const int k = 3 * arm + a;
    if (!skeleton.is_free(k)) continue;
    const std::vector<Vec3> ring = gizmo.ring_points(a, 72);
    int first = -1;
    for (int i = 0; i < 72 && first < 0; ++i) {
      const Eigen::Vector2d px = gizmo.to_pixel(ring[i]);
      if (gizmo.pick(px) == a && px.x() > 320 && px.x() < kWidth - 310) first = i;
    }
    if (first < 0) continue;
    const int direction = start[k] + 0.4 < skeleton.upper(k) ? 1 : -1;
    const Eigen::Vector2d at = gizmo.to_pixel(ring[first]);
    mouse(at.x(), at.y(), false);
    EXPECT_EQ(app_->viewport().hovered_ring(), a) << "hovering highlights the ring";
    mouse(at.x(), at.y(), true);
    EXPECT_EQ(app_->viewport().turning_ring(), a);
    EXPECT_EQ(editor.selected(), arm) << "a click on a ring keeps the joint selected";
    // Along the ring, 4 x 5 degrees, with a few more frames held still at the end.
    Eigen::Vector2d px = at;
    for (int i = 1; i <= 4; ++i) {
      px = gizmo.to_pixel(ring[((first + direction * i) % 72 + 72) % 72]);
      mouse(px.x(), px.y(), true);
    }
    mouse(px.x(), px.y(), true);
    mouse(px.x(), px.y(), false);
    EXPECT_EQ(app_->viewport().turning_ring(), -1);
    const VecX delta = editor.pose() - start;
    // Collision-aware the turn may stop short of a limb, but it turns and only this coordinate.
    EXPECT_GT(direction * delta[k], 2.0 * kDegToRad) << "coordinate " << a;
    EXPECT_LT(direction * delta[k], 20.0 * kDegToRad + 1e-3);
    VecX others = delta;
    others[k] = 0.0;
    EXPECT_EQ(others.norm(), 0.0);
    double clearance = 0.0;
    editor.energy_of(editor.pose(), &clearance);
    EXPECT_GT(clearance, 0.0);
    editor.undo();
    EXPECT_TRUE(editor.pose().isApprox(start)) << "one undo entry for the drag";
    EXPECT_FALSE(editor.can_undo());
    return;
  }
  FAIL() << "no ring of LeftArm could be grabbed";
}

// Blender's numpad: 1/3/7 front, right, top; with Ctrl back, left, bottom; 5 orthographic, where
// picking still finds the joint under the pointer.
TEST_F(ScriptedUiTest, CtrlNumpadGivesTheOppositeViewsAndNumpadFiveOrthographic) {
  render::OrbitCamera& camera = app_->viewport().camera;
  mouse(5, kHeight / 2, false);
  press(ui::keys::kKp1);
  EXPECT_EQ(camera.yaw, 0.0);
  press(ui::keys::kKp1, true);
  EXPECT_NEAR(camera.yaw, kPi, 1e-12) << "Ctrl+1: from the back";
  press(ui::keys::kKp3);
  EXPECT_NEAR(camera.yaw, 0.5 * kPi, 1e-12);
  press(ui::keys::kKp3, true);
  EXPECT_NEAR(camera.yaw, -0.5 * kPi, 1e-12) << "Ctrl+3: from the left";
  press(ui::keys::kKp7, true);
  EXPECT_LT(camera.pitch, -80.0 * kDegToRad) << "Ctrl+7: from below";
  press(ui::keys::kKp7);
  EXPECT_GT(camera.pitch, 80.0 * kDegToRad);
  press(ui::keys::kKp1);
  EXPECT_FALSE(camera.orthographic);
  press(ui::keys::kKp5);
  ASSERT_TRUE(camera.orthographic);
  // Parallel rays: a joint further back is no smaller, and a click on its dot still selects it.
  ui::Editor& editor = app_->editor();
  const int hand = editor.character().skeleton.find("RightHand");
  const Eigen::Vector2d at = pixel_of(hand);
  mouse(at.x(), at.y(), false);
  mouse(at.x(), at.y(), true);
  mouse(at.x(), at.y(), false);
  EXPECT_EQ(editor.selected(), hand);
  press(ui::keys::kKp5);
  EXPECT_FALSE(camera.orthographic);
}

TEST_F(ScriptedUiTest, EscapeClosesAnOpenMenu) {
  click(22, 9);  // "File" in the menu bar
  frame();
  ASSERT_TRUE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) << "the File menu opened";
  press(ui::keys::kEscape);
  EXPECT_FALSE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId));
}

TEST_F(ScriptedUiTest, CtrlOBrowsesTheCurrentFilesFolderAndATypedNameOpensThere) {
  ui::Editor& editor = app_->editor();
  const fs::path folder = fs::absolute(UNTANGLE_BENCH_DIR "/unfold").lexically_normal();
  ImGuiIO& io = ImGui::GetIO();
  mouse(5, kHeight / 2, false);
  io.KeyCtrl = true;
  io.KeysDown[ui::keys::kO] = true;
  frame();
  io.KeysDown[ui::keys::kO] = false;
  io.KeyCtrl = false;
  frame();
  frame();
  ui::FileBrowser& browser = app_->panels().browser();
  EXPECT_EQ(fs::path(browser.directory()), folder) << "the dialog starts in the open file's folder";
  bool listed = false;
  for (const ui::BrowserEntry& e : browser.entries()) listed |= e.name == "pose_000.glb" && !e.folder;
  EXPECT_TRUE(listed);
  // The name field holds the file's bare name: Enter opens it from the listed folder (not from
  // the working directory, where no pose_000.glb is).
  ASSERT_FALSE(fs::exists("pose_000.glb"));
  io.KeysDown[ui::keys::kEnter] = true;
  frame();
  io.KeysDown[ui::keys::kEnter] = false;
  frame();
  EXPECT_TRUE(editor.messages().empty()) << editor.messages().front();
  EXPECT_EQ(fs::path(editor.path()), folder / "pose_000.glb");
  EXPECT_TRUE(editor.has_character());
}

TEST_F(ScriptedUiTest, ClosingWithNothingUnsavedQuitsAtOnce) {
  app_->panels().request_close(app_->editor());
  EXPECT_TRUE(app_->panels().quit());
}

TEST_F(ScriptedUiTest, FrameLoopNeverWaitsOnTheSolver) {
  // Big batches: each takes the solver a few milliseconds, so a frame that waited for one would
  // show on most frames. The run is restarted whenever it finishes until enough frames are seen.
  ui::Editor& editor = app_->editor();
  editor.set_steps_per_frame(200);
  std::vector<double> fetch_ms;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (fetch_ms.size() < 120 && std::chrono::steady_clock::now() < deadline) {
    if (editor.view() != ui::View::kSolving) {
      editor.reset();
      editor.play();
    }
    frame();
    if (editor.view() == ui::View::kSolving) fetch_ms.push_back(editor.last_fetch_ms());
  }
  ASSERT_GE(fetch_ms.size(), 120u);
  // The UI can be held up only while the solver holds the lock, which it takes only to swap a
  // snapshot in. Wall-clock figures include preemption on two shared cores (llvmpipe's threads, the
  // solver, other tests), so single frames are not judged: the median must be far below a batch,
  // and even the rare preempted fetch far below a whole run.
  std::sort(fetch_ms.begin(), fetch_ms.end());
  const double median = fetch_ms[fetch_ms.size() / 2];
  EXPECT_LT(median, 0.5) << "max " << fetch_ms.back() << " ms over " << fetch_ms.size() << " frames";
  const runtime::LockTimes locks = editor.lock_times();
  EXPECT_LT(locks.max_publish_ms, 50.0);
  EXPECT_LT(locks.max_fetch_ms, 50.0);
}

}  // namespace
}  // namespace untangle::app

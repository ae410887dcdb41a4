// The "done when", through the built editor as a script drives it: `untangle --headless
// --events FILE --save-pose OUT.glb` on the benchmark character, with --joints-json telling where
// each joint is on screen. A click on a hand changes no joint; a 120-pixel drag of a hand moves
// only that arm; a collision-aware drag of a hand into the chest ends clear of it; the wheel held
// mid-drag shortens the IK chain; Blender's modal keys (R X 30 Enter, G then Escape, Alt+R).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/character.h"
#include "rig/body.h"
#include "rig/euler.h"
#include "rig/forward_kinematics.h"
#include "solver/energy.h"
#include "solver/pose_drag.h"

namespace untangle {
namespace {

namespace fs = std::filesystem;
const char kPose[] = UNTANGLE_BENCH_DIR "/unfold/pose_000.glb";
const char kSize[] = "960x640";
constexpr double kStillDegrees = 0.5;  // "unchanged" in the sense

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

class ScriptedFlowsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("untangle_flows_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    ::setenv("UNTANGLE_STATE_DIR", (dir_ / "state").c_str(), 1);  // no autosave or recent files of the user's
    auto reference = io::load_character(kPose);
    ASSERT_TRUE(reference.is_ok()) << reference.status().message();
    reference_ = std::move(*reference);
    ASSERT_EQ(run("--joints-json " + path("joints.json")), 0) << err_;
    const nlohmann::json joints = nlohmann::json::parse(read_text(dir_ / "joints.json"));
    for (auto it = joints.begin(); it != joints.end(); ++it) pixel_[it.key()] = {it.value()[0], it.value()[1]};
    ASSERT_EQ(pixel_.size(), std::size_t(reference_.skeleton.joint_count()));
  }
  void TearDown() override {
    if (!std::getenv("UNTANGLE_KEEP_TEMP")) fs::remove_all(dir_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // The editor headless on the benchmark pose with `flags`; its exit code (stderr in err_).
  int run(const std::string& flags) {
    const std::string command = std::string(UNTANGLE_EDITOR) + " --headless --size " + kSize + " " + flags + " " +
                                kPose + " 2> " + path("stderr.txt");
    const int status = std::system(command.c_str());
    err_ = read_text(dir_ / "stderr.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  // Plays `script` and returns the saved pose.
  VecX play(const std::string& script, const std::string& flags = "") {
    std::ofstream(dir_ / "events.txt") << script;
    EXPECT_EQ(run("--events " + path("events.txt") + " --save-pose " + path("out.glb") + " " + flags), 0) << err_;
    auto saved = io::load_character(path("out.glb"));
    EXPECT_TRUE(saved.is_ok()) << saved.status().message();
    return saved.is_ok() ? saved->pose : VecX();
  }
  std::string at(const std::string& joint, double dx = 0.0, double dy = 0.0) const {
    const auto& p = pixel_.at(joint);
    return std::to_string(p.first + dx) + " " + std::to_string(p.second + dy);
  }
  int joint(const std::string& name) const { return reference_.skeleton.find(name); }
  // Degrees between joint j's local rotations in two poses.
  double turned_degrees(const VecX& a, const VecX& b, int j) const {
    return rig::rotation_angle_between(rig::euler_to_quat(a.segment<3>(3 * j)), rig::euler_to_quat(b.segment<3>(3 * j))) *
           kRadToDeg;
  }
  Vec3 position(const VecX& q, const std::string& name) const {
    return rig::joint_positions(reference_.skeleton, q)[joint(name)];
  }
  double min_clearance(const VecX& q) const {
    const rig::Body body = rig::build_body(reference_.skeleton);
    std::vector<double> c;
    solver::RepulsiveEnergy(reference_.skeleton, body).evaluate(q, &c);
    return *std::min_element(c.begin(), c.end());
  }
  // The hand, the joints its drag moves and everything below them.
  std::vector<int> arm_of(const std::string& hand) const {
    std::vector<int> arm = solver::drag_chain(reference_.skeleton, joint(hand), solver::DragOptions::kLimbChain);
    for (int j = 0; j < reference_.skeleton.joint_count(); ++j) {
      for (int a = j; a >= 0; a = reference_.skeleton.joint(a).parent) {
        if (a == joint(hand) || a == arm.back()) {
          arm.push_back(j);
          break;
        }
      }
    }
    return arm;
  }

  fs::path dir_;
  std::string err_;
  io::Character reference_;
  std::map<std::string, std::pair<double, double>> pixel_;
};

TEST_F(ScriptedFlowsTest, AClickOnAHandChangesNoJoint) {
  const VecX untouched = play("wait 2\n");  // the pose as saved with no input at all
  const VecX clicked = play("move " + at("RightHand") + "\ndown left\nwait 3\nup left\nwait 2\n");
  ASSERT_EQ(clicked.size(), untouched.size());
  EXPECT_EQ(clicked, untouched) << "a click selects; it must not move any limb";
}

TEST_F(ScriptedFlowsTest, A120PixelDragOfAHandMovesOnlyThatArm) {
  // To the left, away from the body: 120 px over 30 frames, then held a moment.
  const VecX q = play("move " + at("RightHand") + "\ndown left\ndrag " + at("RightHand") + " " +
                      at("RightHand", -120.0) + " 30\nwait 5\nup left\n");
  ASSERT_EQ(q.size(), reference_.pose.size());
  EXPECT_GT((position(q, "RightHand") - position(reference_.pose, "RightHand")).norm(), 0.10) << "the hand follows";
  const std::vector<int> arm = arm_of("RightHand");
  for (int j = 0; j < reference_.skeleton.joint_count(); ++j) {
    if (std::find(arm.begin(), arm.end(), j) != arm.end()) continue;
    EXPECT_LT(turned_degrees(q, reference_.pose, j), kStillDegrees) << reference_.skeleton.joint(j).name;
  }
}

TEST_F(ScriptedFlowsTest, ACollisionAwareDragOfAHandIntoTheChestEndsClear) {
  // Into the chest and held there, pressing, for half a second.
  const VecX q = play("move " + at("RightHand") + "\ndown left\ndrag " + at("RightHand") + " " + at("Chest") +
                      " 40\nwait 30\nup left\n");
  ASSERT_EQ(q.size(), reference_.pose.size());
  const Vec3 chest = position(reference_.pose, "Chest");
  EXPECT_LT((position(q, "RightHand") - chest).norm(), (position(reference_.pose, "RightHand") - chest).norm() - 0.03)
      << "the hand went toward the chest";
  EXPECT_GT(min_clearance(q), 0.001) << "it stops short of every limb, with a margin";
}

TEST_F(ScriptedFlowsTest, TheWheelMidDragShortensTheIkChain) {
  // One bone less than the limb: only the forearm turns, the upper arm holds.
  const VecX q = play("move " + at("RightHand") + "\ndown left\nwheel -1\ndrag " + at("RightHand") + " " +
                      at("RightHand", -60.0, 40.0) + " 20\nup left\n");
  ASSERT_EQ(q.size(), reference_.pose.size());
  EXPECT_LT(turned_degrees(q, reference_.pose, joint("RightArm")), 1e-6);
  EXPECT_GT(turned_degrees(q, reference_.pose, joint("RightForeArm")), 2.0);
  // PageUp while held: one bone more than the limb, so the chest leans in too.
  const VecX longer = play("move " + at("RightHand") + "\ndown left\nkey pageup\ndrag " + at("RightHand") + " " +
                           at("RightHand", -60.0, 40.0) + " 20\nup left\n");
  ASSERT_EQ(longer.size(), reference_.pose.size());
  EXPECT_GT(turned_degrees(longer, reference_.pose, joint("Chest")), 0.1);
  EXPECT_LT(turned_degrees(longer, reference_.pose, joint("Spine")), 1e-6) << "but no further";
}

TEST_F(ScriptedFlowsTest, RXThirtyEnterTurnsTheJointsXByThirtyDegrees) {
  const int j = joint("LeftUpLeg");
  const rig::Skeleton& s = reference_.skeleton;
  const bool room_up = reference_.pose[3 * j] + 30.0 * kDegToRad <= s.upper(3 * j);
  const VecX q = play(std::string("key r\nkey x\n") + (room_up ? "" : "key minus\n") + "key 3\nkey 0\nwait 2\nkey enter\n",
                      "--select LeftUpLeg");
  ASSERT_EQ(q.size(), reference_.pose.size());
  VecX delta = q - reference_.pose;
  EXPECT_NEAR(std::abs(delta[3 * j]) * kRadToDeg, 30.0, 1e-3);
  delta[3 * j] = 0.0;
  EXPECT_LT(delta.cwiseAbs().maxCoeff(), 1e-5) << "nothing else turns";
}

TEST_F(ScriptedFlowsTest, GCancelsWithEscapeOrARightClickConfirmsWithAClickAndAltRClears) {
  const VecX cancelled = play("move " + at("RightHand") + "\nkey g\ndrag " + at("RightHand") + " " +
                              at("RightHand", -80.0) + " 10\nkey escape\nwait 2\n", "--select RightHand");
  const VecX untouched = play("wait 2\n");
  EXPECT_EQ(cancelled, untouched);
  const VecX right_clicked = play("move " + at("RightHand") + "\nkey g\ndrag " + at("RightHand") + " " +
                                  at("RightHand", -80.0) + " 10\ndown right\nup right\nwait 2\n",
                                  "--select RightHand");
  EXPECT_EQ(right_clicked, untouched) << "a right-click cancels too";
  const VecX confirmed = play("move " + at("RightHand") + "\nkey g\ndrag " + at("RightHand") + " " +
                              at("RightHand", -80.0) + " 10\ndown left\nup left\nwait 2\n", "--select RightHand");
  EXPECT_GT((position(confirmed, "RightHand") - position(untouched, "RightHand")).norm(), 0.05)
      << "a left click confirms the grab where the pointer took the hand";
  const int j = joint("RightForeArm");
  const VecX cleared = play("key r alt\nwait 2\n", "--select RightForeArm");
  for (int c = 0; c < 3; ++c) {
    const int k = 3 * j + c;
    EXPECT_NEAR(cleared[k], std::clamp(0.0, reference_.skeleton.lower(k), reference_.skeleton.upper(k)), 1e-5);
  }
}

// The same flows in a real window (GLFW on Xvfb) with real X input from xdotool
// (real_window_flow.sh); skipped where either is missing.
class RealWindowFlowsTest : public ScriptedFlowsTest {
 protected:
  void SetUp() override {
    if (std::system("command -v xvfb-run > /dev/null && command -v xdotool > /dev/null") != 0) {
      // On CI they must be there (install-deps.sh installs them): a skip would hide a broken window.
      if (std::getenv("CI")) FAIL() << "xvfb-run or xdotool is missing on CI";
      GTEST_SKIP() << "xvfb-run or xdotool is not installed";
    }
    ScriptedFlowsTest::SetUp();
  }
  // Runs one flow of real_window_flow.sh; the pose the window saved.
  VecX flow(const std::string& name) {
    const std::string command = "xvfb-run -a -s '-screen 0 1280x900x24' bash " UNTANGLE_SOURCE_DIR
                                "/tests/app/real_window_flow.sh " + std::string(UNTANGLE_EDITOR) + " " + kPose +
                                " " + dir_.string() + " " + name + " > " + path("flow.log") + " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << read_text(dir_ / "flow.log");
    auto saved = io::load_character(path("out.glb"));
    EXPECT_TRUE(saved.is_ok()) << saved.status().message() << "\n" << read_text(dir_ / "flow.log");
    return saved.is_ok() ? saved->pose : VecX();
  }
};

TEST_F(RealWindowFlowsTest, AClickSelectsAndA120PixelDragMovesOnlyTheArm) {
  const VecX q = flow("arm");
  ASSERT_EQ(q.size(), reference_.pose.size());
  EXPECT_EQ(read_text(dir_ / "title.click").find('*'), std::string::npos) << "the click left nothing unsaved";
  EXPECT_NE(read_text(dir_ / "title.drag").find("pose_000.glb*"), std::string::npos) << read_text(dir_ / "title.drag");
  EXPECT_GT((position(q, "RightHand") - position(reference_.pose, "RightHand")).norm(), 0.10);
  const std::vector<int> arm = arm_of("RightHand");
  for (int j = 0; j < reference_.skeleton.joint_count(); ++j) {
    if (std::find(arm.begin(), arm.end(), j) != arm.end()) continue;
    EXPECT_LT(turned_degrees(q, reference_.pose, j), kStillDegrees) << reference_.skeleton.joint(j).name;
  }
}

TEST_F(RealWindowFlowsTest, ADragOfTheHandIntoTheChestEndsClear) {
  const VecX q = flow("chest");
  ASSERT_EQ(q.size(), reference_.pose.size());
  const Vec3 chest = position(reference_.pose, "Chest");
  EXPECT_LT((position(q, "RightHand") - chest).norm(), (position(reference_.pose, "RightHand") - chest).norm() - 0.03);
  EXPECT_GT(min_clearance(q), 0.001);
}

TEST_F(ScriptedFlowsTest, ABadScriptLineExitsTwoNamingFileAndLine) {
  std::ofstream(dir_ / "events.txt") << "move 10 10\n# fine\ndrag 1 2 3 four 5\n";
  EXPECT_EQ(run("--events " + path("events.txt") + " --save-pose " + path("out.glb")), 2);
  EXPECT_NE(err_.find("events.txt:3:"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(dir_ / "out.glb")) << "nothing runs, nothing is written";
  EXPECT_EQ(run("--frames 3x"), 2);
  EXPECT_NE(err_.find("--frames"), std::string::npos) << err_;
  EXPECT_EQ(run("--size 960x"), 2);
  // An output that cannot be written is exit 2 naming it, in the window and headless alike.
  EXPECT_EQ(run("--save-pose " + path("no/such/dir/out.glb")), 2);
  EXPECT_NE(err_.find("no/such/dir/out.glb"), std::string::npos) << err_;
}

}  // namespace
}  // namespace untangle

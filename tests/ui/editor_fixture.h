#pragma once
// One editor with the benchmark's first tangled pose open, its state folder a fresh temporary
// directory (kept with UNTANGLE_KEEP_TEMP=1), for the editor's logic tests.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "rig/forward_kinematics.h"
#include "ui/editor.h"

namespace untangle::ui::testing {

inline const char* const kBenchPose = UNTANGLE_BENCH_DIR "/unfold/pose_000.glb";

class EditorFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = std::filesystem::temp_directory_path() / ("untangle_editor_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    editor_ = std::make_unique<Editor>(dir_.string());
    Status s = editor_->open(kBenchPose);
    ASSERT_TRUE(s.is_ok()) << s.message();
  }
  void TearDown() override {
    editor_.reset();
    if (!std::getenv("UNTANGLE_KEEP_TEMP")) std::filesystem::remove_all(dir_);
  }
  Vec3 position(int joint) const {
    return rig::joint_positions(editor_->character().skeleton, editor_->pose())[joint];
  }
  int joint(const char* name) const { return editor_->character().skeleton.find(name); }
  // Runs frames until the run has finished (or the deadline passes), like the UI does.
  void run_until_done(double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (editor_->view() == View::kSolving && std::chrono::steady_clock::now() < deadline) {
      editor_->update(1.0 / 60.0);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }

  std::filesystem::path dir_;
  std::unique_ptr<Editor> editor_;
};

}  // namespace untangle::ui::testing

#pragma once
// The fixture of the write tests (gltf_write_test.cc, animation_write_test.cc): the bench rig, a
// pose of it, and a motion from rest to that pose, with a temp folder for what they write.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "glb_edit.h"
#include "io/character.h"
#include "rig/motion.h"

namespace untangle::test {

class GltfWrite : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = make_temp_dir("write");
    rig_ = load_ok(bench("rig.glb"));
    auto q = io::match_pose(rig_, load_ok(bench("unfold/pose_007.glb")));
    ASSERT_TRUE(q.is_ok());
    pose_ = *q;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Rest to pose_ in `frames` frames, linear in q.
  rig::Motion motion(int frames, double fps = 30.0) const {
    rig::Motion m;
    m.fps = fps;
    for (int k = 0; k < frames; ++k) m.frames.push_back(pose_ * (static_cast<double>(k) / (frames - 1)));
    return m;
  }

  std::string dir_;
  io::Character rig_;
  VecX pose_;
};

}  // namespace untangle::test

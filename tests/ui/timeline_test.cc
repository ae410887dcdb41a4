// The timeline's clips: choosing, stepping frames, dropping computed clips, and a file's keyed
// animation sampled into frames.
#include "ui/timeline.h"

#include <gtest/gtest.h>

#include "rig/forward_kinematics.h"
#include "support/test_rig.h"

namespace untangle::ui {
namespace {

rig::Motion ramp(int frames, double fps, double scale) {
  rig::Motion m;
  m.fps = fps;
  for (int f = 0; f < frames; ++f) m.frames.push_back(VecX::Constant(3, scale * f));
  return m;
}

TEST(TimelineTest, StepsFramesWithinTheClipAndPauses) {
  Timeline t;
  t.set_motion(ramp(10, 30.0, 1.0));
  t.playing = true;
  t.step(3);
  EXPECT_FALSE(t.playing);
  EXPECT_EQ(t.frame(), 3);
  EXPECT_EQ(t.pose()[0], 3.0);
  t.step(-5);
  EXPECT_EQ(t.frame(), 0);
  t.step(100);
  EXPECT_EQ(t.frame(), 9);
}

TEST(TimelineTest, ClipsAreChosenAndComputedOnesDropWhileTheFilesStay) {
  Timeline t;
  t.set_clips({{"walk", ramp(5, 30.0, 1.0), false}, {"jump", ramp(8, 24.0, 2.0), false}});
  EXPECT_EQ(t.current(), 0);
  t.select(1);
  EXPECT_EQ(t.motion().fps, 24.0);
  t.step(2);
  EXPECT_EQ(t.pose()[0], 4.0);
  t.add_clip({"computed: unfold", ramp(3, 30.0, 10.0), true});
  EXPECT_TRUE(t.computed());
  EXPECT_EQ(t.current(), 2);
  t.drop_computed();
  ASSERT_EQ(t.clips().size(), 2u);
  EXPECT_FALSE(t.computed());
  EXPECT_EQ(t.frame(), 0);
}

TEST(TimelineTest, KeyedAnimationsAreSampledAtTheFrameRateBetweenTheirKeys) {
  const rig::Skeleton skeleton = testing::make_humanoid();
  const int arm = skeleton.find("LeftArm");
  VecX a = rig::rest_pose(skeleton), b = a;
  b[3 * arm + 2] = 0.8;
  rig::KeyedMotion keys;
  keys.times = {0.5, 1.5};  // starts late: frames count from the first key
  for (const VecX& q : {a, b}) {
    std::vector<Quat> local;
    for (int j = 0; j < skeleton.joint_count(); ++j)
      local.push_back(rig::local_rotation(skeleton.joint(j), q.segment<3>(3 * j)));
    keys.rotation.push_back(local);
  }
  const rig::Motion m = sample_keys(skeleton, keys, 10.0);
  ASSERT_EQ(m.frames.size(), 11u);
  EXPECT_NEAR(m.frames.front()[3 * arm + 2], 0.0, 1e-9);
  EXPECT_NEAR(m.frames.back()[3 * arm + 2], 0.8, 1e-9);
  EXPECT_NEAR(m.frames[5][3 * arm + 2], 0.4, 1e-6);  // halfway: the slerp of one axis is linear
  keys.interpolation = rig::KeyInterpolation::kStep;
  EXPECT_NEAR(sample_keys(skeleton, keys, 10.0).frames[5][3 * arm + 2], 0.0, 1e-9);
}

}  // namespace
}  // namespace untangle::ui

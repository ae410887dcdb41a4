#include "solver/output_motion.h"

#include <gtest/gtest.h>

#include <random>

#include "solver/certify.h"
#include "solver/interpolate.h"
#include "solver/smooth.h"
#include "support/test_rig.h"

namespace untangle::solver {
namespace {

// The motion people get starts and ends on the walk's poses, passes its check as players slerp it,
// and carries the metrics of exactly the frames it holds (callers report them without measuring
// again): smoothed, unsmoothed, and smoothed but given up because the smoothing came out sharper
// than the plain resampling (seed 15's walk is nearly straight already: both branches are seen).
TEST(OutputMotion, FramesAreCheckedAndCarryTheirOwnMetrics) {
  const rig::Skeleton skeleton = testing::make_humanoid();
  const rig::Body body = rig::build_body(skeleton);
  int kept_smoothed = 0, gave_up = 0;
  for (unsigned seed : {15u, 16u, 17u, 18u}) {
    std::mt19937 rng(seed);
    const VecX a = testing::random_clear_pose(skeleton, body, rng);
    const VecX b = testing::random_clear_pose(skeleton, body, rng);
    const InterpolateResult raw = interpolate(skeleton, body, a, b);
    ASSERT_TRUE(raw.success);
    for (bool smooth : {true, false}) {
      OutputMotionOptions options;
      options.smooth = smooth;
      const OutputMotion out = make_output_motion(skeleton, body, raw.path, options);
      ASSERT_TRUE(out.ok);
      EXPECT_TRUE(out.check.intersection_free);
      const double spacing = options.speed / options.fps;
      const std::vector<VecX> plain = resample_path(raw.path, frames_for_spacing(raw.path, spacing));
      const std::vector<VecX> smoothed = smooth_path(skeleton, body, raw.path, spacing);
      const bool sharper =
          measure_path(skeleton, smoothed).sharpest_corner > measure_path(skeleton, plain).sharpest_corner;
      EXPECT_EQ(out.smoothed, smooth && !sharper);
      EXPECT_EQ(out.motion.frames.size(), (out.smoothed ? smoothed : plain).size());
      EXPECT_TRUE((out.motion.frames.front().array() == a.array()).all());
      EXPECT_TRUE((out.motion.frames.back().array() == b.array()).all());
      const PathMetrics measured = measure_path(skeleton, out.motion.frames);
      EXPECT_EQ(out.metrics.length, measured.length);
      EXPECT_EQ(out.metrics.sharpest_corner, measured.sharpest_corner);
      if (smooth) ++(out.smoothed ? kept_smoothed : gave_up);
    }
  }
  EXPECT_GT(kept_smoothed, 0);
  EXPECT_GT(gave_up, 0);
}

// The check is what certifies the written motion, so the smoothing only samples its steps. Frames
// that fail the check (here a straight slerp through the body, standing in for a sampled step that
// came too close between its samples) are replaced by the path smoothed again with every step
// certified; when the smoothing certified its steps already, by the raw states.
TEST(OutputMotion, FramesFailingTheirCheckAreSmoothedAgainCertifyingEveryStep) {
  const rig::Skeleton skeleton = testing::make_humanoid();
  const rig::Body body = rig::build_body(skeleton);
  const MotionChecker checker(skeleton, body);
  std::mt19937 rng(3);
  VecX a, b;
  bool through = false;
  for (int tries = 0; tries < 50 && !through; ++tries) {
    a = testing::random_clear_pose(skeleton, body, rng);
    b = testing::random_clear_pose(skeleton, body, rng);
    rig::Motion straight;
    straight.frames = {a, b};
    through = !checker.check_keyed(rig::keyed_from_motion(skeleton, straight)).intersection_free;
  }
  ASSERT_TRUE(through) << "no random pair whose straight slerp passes through the body";
  const InterpolateResult raw = interpolate(skeleton, body, a, b);
  ASSERT_TRUE(raw.success);
  for (const bool certified_first : {false, true}) {
    OutputMotionOptions options;
    options.certify_smoothing = certified_first;
    OutputMotion out = shape_output_motion(skeleton, body, raw.path, options);
    ASSERT_TRUE(out.smoothed);
    out.motion.frames = {a, b};
    check_output_motion(skeleton, body, raw.path, options, out);
    ASSERT_TRUE(out.ok);
    EXPECT_TRUE(out.check.intersection_free);
    EXPECT_EQ(out.resmoothed, !certified_first);
    EXPECT_EQ(out.smoothed, !certified_first);
    if (certified_first) EXPECT_EQ(out.motion.frames, raw.path);
    EXPECT_GT(out.motion.frames.size(), 2u);
    EXPECT_TRUE((out.motion.frames.front().array() == a.array()).all());
    EXPECT_TRUE((out.motion.frames.back().array() == b.array()).all());
  }
}

}  // namespace
}  // namespace untangle::solver

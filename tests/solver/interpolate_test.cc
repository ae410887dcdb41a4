#include "solver/interpolate.h"

#include <gtest/gtest.h>

#include <random>

#include "support/test_rig.h"

namespace untangle::solver {
namespace {

class InterpolateTest : public ::testing::Test {
 protected:
  rig::Skeleton skeleton_ = testing::make_humanoid();
  rig::Body body_ = rig::build_body(skeleton_);
};

TEST_F(InterpolateTest, RandomPairsMeetOnACertifiedPathEndingExactlyOnBothPoses) {
  std::mt19937 rng(12);
  for (int i = 0; i < 4; ++i) {
    const VecX a = testing::random_clear_pose(skeleton_, body_, rng, 0.005, 0.8);
    const VecX b = testing::random_clear_pose(skeleton_, body_, rng, 0.005, 0.8);
    const InterpolateResult r = interpolate(skeleton_, body_, a, b);
    ASSERT_TRUE(r.success) << r.detail;
    EXPECT_TRUE((r.path.front().array() == a.array()).all());
    EXPECT_TRUE((r.path.back().array() == b.array()).all());
    EXPECT_TRUE(check_path(skeleton_, body_, r.path).intersection_free) << i;
  }
}

TEST_F(InterpolateTest, FrontsMoveTowardEachOther) {
  std::mt19937 rng(13);
  const VecX a = testing::random_clear_pose(skeleton_, body_, rng);
  const VecX b = testing::random_clear_pose(skeleton_, body_, rng);
  Interpolator walk(skeleton_, body_, a, b, {});
  const double start_gap = walk.gap();
  for (int i = 0; i < 20 && walk.step(); ++i) {
  }
  EXPECT_LT(walk.gap(), start_gap);
}

TEST_F(InterpolateTest, GivingUpIsReportedWithWhatWasReached) {
  std::mt19937 rng(14);
  const VecX a = testing::random_clear_pose(skeleton_, body_, rng);
  const VecX b = testing::random_clear_pose(skeleton_, body_, rng);
  InterpolateOptions options;
  options.max_iterations = 3;
  options.allow_fallback = false;
  const InterpolateResult r = interpolate(skeleton_, body_, a, b, options);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.route, Route::kFailed);
  EXPECT_GT(r.gap, 0.0);
  EXPECT_NE(r.detail.find("stalled"), std::string::npos);
}

TEST_F(InterpolateTest, FixedCoordinatesBlendAlongTheArcLength) {
  VecX a = rig::rest_pose(skeleton_), b = a;
  b[1] = 0.6;  // the root's y rotation differs
  std::vector<VecX> path = {a, a, a};
  path[1][3 * skeleton_.find("Spine")] = 0.1;
  path[2][3 * skeleton_.find("Spine")] = 0.2;
  blend_fixed_coordinates(skeleton_, a, b, path);
  EXPECT_DOUBLE_EQ(path[0][1], 0.0);
  EXPECT_NEAR(path[1][1], 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(path[2][1], 0.6);
}

}  // namespace
}  // namespace untangle::solver

namespace untangle::solver {
namespace {

TEST_F(InterpolateTest, StalledWalkTriesTheUnfoldedRouteAndSaysSo) {
  std::mt19937 rng(16);
  const VecX a = testing::random_clear_pose(skeleton_, body_, rng);
  const VecX b = testing::random_clear_pose(skeleton_, body_, rng);
  InterpolateOptions options;
  options.max_iterations = 3;  // too few for either walk: both routes are tried and reported
  const InterpolateResult r = interpolate(skeleton_, body_, a, b, options);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.detail.find("stalled"), std::string::npos) << r.detail;
  EXPECT_NE(r.detail.find("unfolded poses could not be joined"), std::string::npos) << r.detail;
}

TEST_F(InterpolateTest, KeepGoingStopsTheSearchWithoutTheFallback) {
  std::mt19937 rng(17);
  const VecX a = testing::random_clear_pose(skeleton_, body_, rng);
  const VecX b = testing::random_clear_pose(skeleton_, body_, rng);
  int asked = 0;
  InterpolateOptions options;
  options.keep_going = [&asked] { return ++asked <= 3; };
  const InterpolateResult r = interpolate(skeleton_, body_, a, b, options);
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_EQ(asked, 4);  // the fallback's unfolding was not started
  EXPECT_NE(r.detail.find("stopped by its caller"), std::string::npos) << r.detail;
}

}  // namespace
}  // namespace untangle::solver

#include "solver/smooth.h"

#include <gtest/gtest.h>

#include <random>

#include "solver/certify.h"
#include "solver/interpolate.h"
#include "solver/path_metrics.h"
#include "support/test_rig.h"

namespace untangle::solver {
namespace {

TEST(Smooth, SmoothedPathStaysCertifiedEndsOnTheSamePosesAndIsNoLonger) {
  const rig::Skeleton skeleton = testing::make_humanoid();
  const rig::Body body = rig::build_body(skeleton);
  std::mt19937 rng(15);
  const VecX a = testing::random_clear_pose(skeleton, body, rng);
  const VecX b = testing::random_clear_pose(skeleton, body, rng);
  const InterpolateResult raw = interpolate(skeleton, body, a, b);
  ASSERT_TRUE(raw.success);
  const std::vector<VecX> smooth = smooth_path(skeleton, body, raw.path, 0.05);
  EXPECT_TRUE((smooth.front().array() == a.array()).all());
  EXPECT_TRUE((smooth.back().array() == b.array()).all());
  EXPECT_TRUE(check_path(skeleton, body, smooth).intersection_free);
  EXPECT_LE(measure_path(skeleton, smooth).length, measure_path(skeleton, raw.path).length + 1e-9);
  for (size_t k = 1; k < smooth.size(); ++k) EXPECT_LT((smooth[k] - smooth[k - 1]).norm(), 0.2);
}

TEST(Smooth, ResampleSpacesPosesEvenlyAndKeepsTheEnds) {
  const std::vector<VecX> path = {VecX::Zero(2), (VecX(2) << 1, 0).finished(), (VecX(2) << 1, 3).finished()};
  const std::vector<VecX> r = resample_path(path, 5);
  ASSERT_EQ(r.size(), 5u);
  for (size_t k = 1; k < r.size(); ++k) EXPECT_NEAR((r[k] - r[k - 1]).lpNorm<1>(), 1.0, 1e-12);
  EXPECT_TRUE((r.back().array() == path.back().array()).all());
  EXPECT_EQ(frames_for_spacing(path, 0.5), 9);
}

}  // namespace
}  // namespace untangle::solver

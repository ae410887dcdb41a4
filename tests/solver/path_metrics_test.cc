#include "solver/path_metrics.h"

#include <gtest/gtest.h>

#include "support/test_rig.h"

namespace untangle::solver {
namespace {

TEST(PathMetrics, StraightPathHasNoCornerAndItsLength) {
  const rig::Skeleton s = testing::make_humanoid();
  const int knee = 3 * s.find("LeftLeg");
  std::vector<VecX> path(5, rig::rest_pose(s));
  for (int k = 0; k < 5; ++k) path[k][knee] = 0.2 * k;
  const PathMetrics m = measure_path(s, path);
  EXPECT_NEAR(m.length, 0.8, 1e-9);
  EXPECT_NEAR(m.sharpest_corner, 0.0, 1e-4);
}

TEST(PathMetrics, TurningFromOneJointToAnotherIsARightAngle) {
  const rig::Skeleton s = testing::make_humanoid();
  VecX a = rig::rest_pose(s), b = a, c = a;
  b[3 * s.find("LeftLeg")] = 0.3;
  c = b;
  c[3 * s.find("RightLeg")] = 0.4;
  const PathMetrics m = measure_path(s, {a, b, c});
  EXPECT_NEAR(m.length, 0.7, 1e-9);
  EXPECT_NEAR(m.sharpest_corner, 90.0, 1e-6);
}

}  // namespace
}  // namespace untangle::solver

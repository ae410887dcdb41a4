#include "rig/segment_distance.h"

#include <gtest/gtest.h>

#include <random>

namespace untangle::rig {
namespace {

// Brute force over a fine (s, t) grid, refined around the best cell.
double brute_distance(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  double best = 1e300;
  const int n = 400;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const Vec3 a = p1 + (q1 - p1) * (double(i) / n), b = p2 + (q2 - p2) * (double(j) / n);
      best = std::min(best, (a - b).norm());
    }
  return best;
}

TEST(SegmentDistance, MatchesBruteForceOnRandomSegments) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto v = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  for (int i = 0; i < 60; ++i) {
    const Vec3 p1 = v(), q1 = v(), p2 = v(), q2 = v();
    const ClosestPoints cp = closest_points(p1, q1, p2, q2);
    const double brute = brute_distance(p1, q1, p2, q2);
    EXPECT_LE(cp.distance, brute + 1e-12);
    EXPECT_NEAR(cp.distance, brute, 5e-3);
    EXPECT_NEAR((cp.on1 - cp.on2).norm(), cp.distance, 1e-12);
    EXPECT_GE(cp.s, 0.0);
    EXPECT_LE(cp.s, 1.0);
    EXPECT_GE(cp.t, 0.0);
    EXPECT_LE(cp.t, 1.0);
  }
}

TEST(SegmentDistance, ParallelOverlappingSegments) {
  const ClosestPoints cp = closest_points(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 0.3, 0), Vec3(2, 0.3, 0));
  EXPECT_NEAR(cp.distance, 0.3, 1e-12);
}

TEST(SegmentDistance, ParallelDisjointSegmentsMeasureEndToEnd) {
  const ClosestPoints cp = closest_points(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 1, 0), Vec3(3, 1, 0));
  EXPECT_NEAR(cp.distance, std::sqrt(2.0), 1e-12);
}

TEST(SegmentDistance, DegenerateSegmentsArePoints) {
  EXPECT_NEAR(closest_points(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(1, 1, 0)).distance, std::sqrt(2.0),
              1e-12);
  EXPECT_NEAR(closest_points(Vec3(0, 1, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(1, 0, 0)).distance, 1.0, 1e-12);
  EXPECT_NEAR(closest_points(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, 2, 0), Vec3(0, 2, 0)).distance, 2.0, 1e-12);
}

TEST(SegmentDistance, CrossingSegmentsTouch) {
  EXPECT_NEAR(closest_points(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 1, 0)).distance, 0.0, 1e-12);
}

}  // namespace
}  // namespace untangle::rig

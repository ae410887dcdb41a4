#include "solver/interpolation_route.h"

#include <gtest/gtest.h>

#include "io/character.h"
#include "solver/certify.h"

namespace untangle::solver {
namespace {

// Two bench postures whose direct walk stalls (~0.5 rad apart after ~1,200 iterations).
struct StallingPair {
  io::Character rig;
  rig::Body body;
  VecX a, b;
};

StallingPair stalling_pair() {
  StallingPair p;
  p.rig = *io::load_character(UNTANGLE_BENCH_DIR "/rig.glb");
  p.body = rig::build_body(p.rig.skeleton);
  p.a = *io::match_pose(p.rig, *io::load_character(UNTANGLE_BENCH_DIR "/unfold/pose_000.glb"));
  p.b = *io::match_pose(p.rig, *io::load_character(UNTANGLE_BENCH_DIR "/unfold/pose_004.glb"));
  return p;
}

// The fallback unfolds each front from where the walk left it (not from A and B again), streams
// every stage through front(), and the whole route is one certified motion from A to B.
TEST(InterpolationRoute, AStalledWalkUnfoldsFromWhereItStoppedAndJoins) {
  const StallingPair p = stalling_pair();
  InterpolationRoute route(p.rig.skeleton, p.body, p.a, p.b, {});
  VecX stopped_at[2];
  while (route.stage() == InterpolationRoute::Stage::kDirect && route.step()) {
    stopped_at[0] = route.front(0);
    stopped_at[1] = route.front(1);
  }
  ASSERT_EQ(route.stage(), InterpolationRoute::Stage::kUnfoldA);
  EXPECT_TRUE((route.front(0).array() == stopped_at[0].array()).all());
  const int walked = route.iterations();
  bool saw_unfold_b = false, saw_join = false;
  while (route.step()) {
    saw_unfold_b |= route.stage() == InterpolationRoute::Stage::kUnfoldB;
    saw_join |= route.stage() == InterpolationRoute::Stage::kJoin;
  }
  EXPECT_TRUE(saw_unfold_b && saw_join);
  EXPECT_GT(route.iterations(), walked);
  ASSERT_EQ(route.stage(), InterpolationRoute::Stage::kMet);
  const InterpolateResult r = route.result();
  ASSERT_TRUE(r.success) << r.detail;
  EXPECT_EQ(r.route, Route::kThroughUnfolded);
  EXPECT_TRUE((r.path.front().array() == p.a.array()).all());
  EXPECT_TRUE((r.path.back().array() == p.b.array()).all());
  // The poses where the walk stopped are on the motion: the fallback went on from them.
  for (const VecX& q : stopped_at)
    EXPECT_TRUE(std::any_of(r.path.begin(), r.path.end(), [&](const VecX& x) { return (x - q).norm() < 1e-12; }));
  EXPECT_TRUE(check_path(p.rig.skeleton, p.body, r.path).intersection_free);
}

TEST(InterpolationRoute, WithoutTheFallbackAStalledWalkFailsAndSaysWhere) {
  const StallingPair p = stalling_pair();
  InterpolateOptions options;
  options.allow_fallback = false;
  InterpolationRoute route(p.rig.skeleton, p.body, p.a, p.b, options);
  while (route.step()) {
  }
  EXPECT_EQ(route.stage(), InterpolationRoute::Stage::kFailed);
  const InterpolateResult r = route.result();
  EXPECT_FALSE(r.success);
  EXPECT_GT(r.gap, 0.0);
  EXPECT_NE(r.detail.find("stalled"), std::string::npos) << r.detail;
}

}  // namespace
}  // namespace untangle::solver

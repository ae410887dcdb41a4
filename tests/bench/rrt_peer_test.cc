#include "bench/rrt_peer.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "io/character.h"
#include "solver/energy.h"

namespace untangle::bench {
namespace {

// The first benchmark pair, on the first pose's capsules (as untangle-bench --peers plans it).
struct BenchPair {
  io::Character a;
  VecX qb;
  rig::Body body;
};

BenchPair load_pair() {
  StatusOr<io::Character> a = io::load_character(UNTANGLE_BENCH_DIR "/pairs/pose_000.glb");
  StatusOr<io::Character> b = io::load_character(UNTANGLE_BENCH_DIR "/pairs/pose_001.glb");
  EXPECT_TRUE(a.is_ok() && b.is_ok());
  StatusOr<VecX> qb = io::match_pose(*a, *b);
  EXPECT_TRUE(qb.is_ok());
  BenchPair pair{std::move(*a), *qb, {}};
  pair.body = rig::build_body(pair.a.skeleton);
  return pair;
}

// Generous for a planner that solves this pair in well under a second, so that a loaded machine
// does not turn a found path into a timeout; the test never judges the time taken.
RrtPeerOptions short_budget() {
  RrtPeerOptions options;
  options.time_limit = 10.0;
  return options;
}

TEST(RrtPeer, PlansAPathFromAToBWhoseStatesAreAllClearAndWithinTheLimits) {
  const BenchPair pair = load_pair();
  const rig::Skeleton& s = pair.a.skeleton;
  const RrtPeerResult r = plan_rrt_connect(s, pair.body, pair.a.pose, pair.qb, short_budget());
  ASSERT_TRUE(r.solved) << r.status;
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_GE(r.planned_states, 2);
  EXPECT_TRUE(r.path.front().isApprox(pair.a.pose, 1e-12));
  EXPECT_TRUE(r.path.back().isApprox(pair.qb, 1e-12));
  const solver::RepulsiveEnergy energy(s, pair.body);
  for (size_t i = 0; i < r.path.size(); ++i) {
    ASSERT_EQ(r.path[i].size(), s.coordinate_count());
    EXPECT_GT(energy.evaluate(r.path[i]).min_clearance, 0.0) << "state " << i << " of " << r.path.size();
    for (int k = 0; k < s.coordinate_count(); ++k) {
      if (!s.is_free(k)) continue;
      // The box is the limits, widened only as far as the two poses themselves lie outside them.
      const double lo = std::min({s.lower(k), pair.a.pose[k], pair.qb[k]});
      const double hi = std::max({s.upper(k), pair.a.pose[k], pair.qb[k]});
      EXPECT_GE(r.path[i][k], lo) << "state " << i << ", coordinate " << k;
      EXPECT_LE(r.path[i][k], hi) << "state " << i << ", coordinate " << k;
    }
  }
}

TEST(RrtPeer, TheSameSeedPlansTheSamePathAndSimplifyingShortensIt) {
  const BenchPair pair = load_pair();
  RrtPeerOptions options = short_budget();
  const RrtPeerResult first = plan_rrt_connect(pair.a.skeleton, pair.body, pair.a.pose, pair.qb, options);
  const RrtPeerResult again = plan_rrt_connect(pair.a.skeleton, pair.body, pair.a.pose, pair.qb, options);
  options.simplify = false;
  const RrtPeerResult raw = plan_rrt_connect(pair.a.skeleton, pair.body, pair.a.pose, pair.qb, options);
  ASSERT_TRUE(first.solved && again.solved && raw.solved);
  EXPECT_EQ(first.path, again.path);
  // Unsimplified, the path is the planner's own; the simplifier's shortcuts only ever shorten it.
  EXPECT_EQ(static_cast<int>(raw.path.size()), raw.planned_states);
  auto length = [](const std::vector<VecX>& path) {
    double sum = 0.0;
    for (size_t i = 1; i < path.size(); ++i) sum += (path[i] - path[i - 1]).norm();
    return sum;
  };
  EXPECT_LT(length(first.path), length(raw.path));
}

TEST(RrtPeer, NoTimeToPlanIsAFailureWithOmplsReasonAndNoPath) {
  const BenchPair pair = load_pair();
  RrtPeerOptions options;
  options.time_limit = 0.0;
  const RrtPeerResult r = plan_rrt_connect(pair.a.skeleton, pair.body, pair.a.pose, pair.qb, options);
  EXPECT_FALSE(r.solved);
  EXPECT_FALSE(r.status.empty());
  EXPECT_TRUE(r.path.empty());
}

}  // namespace
}  // namespace untangle::bench

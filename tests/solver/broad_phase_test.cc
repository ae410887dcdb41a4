// RepulsiveEnergy's broad phase (energy.h): far pairs reused within a stated error, clearances that
// stay lower bounds, snapshots when the motion outgrows the bound, and walks that stay certified.
#include <gtest/gtest.h>

#include <random>

#include "solver/certify.h"
#include "solver/energy.h"
#include "solver/unfold.h"
#include "support/test_rig.h"

namespace untangle::solver {
namespace {

class BroadPhaseTest : public ::testing::Test {
 protected:
  BroadPhaseTest() {
    options_.enabled = true;
    std::mt19937 rng(21);
    start_ = testing::random_clear_pose(skeleton_, body_, rng, 0.01);
  }
  // A small random move of every free coordinate (radians).
  VecX nudged(const VecX& q, std::mt19937& rng, double size) const {
    std::uniform_real_distribution<double> u(-size, size);
    VecX out = q;
    for (int k = 0; k < skeleton_.coordinate_count(); ++k)
      if (skeleton_.is_free(k)) out[k] += u(rng);
    return rig::clamp_to_limits(skeleton_, out);
  }

  rig::Skeleton skeleton_ = testing::make_humanoid();
  rig::Body body_ = rig::build_body(skeleton_);
  BroadPhase options_;
  VecX start_;
};

TEST_F(BroadPhaseTest, TheFirstEvaluationIsExactAndSplitsTheFarPairs) {
  const RepulsiveEnergy exact(skeleton_, body_), broad(skeleton_, body_, options_);
  VecX ge, gb;
  const EnergySample e = exact.evaluate_with_gradient(start_, ge);
  const EnergySample b = broad.evaluate_with_gradient(start_, gb);
  EXPECT_EQ(broad.snapshots(), 1);
  EXPECT_GT(broad.far_pairs(), 0);
  EXPECT_LT(broad.far_pairs(), static_cast<int>(body_.pairs.size()));
  EXPECT_NEAR(b.energy, e.energy, 1e-12 * e.energy);
  EXPECT_EQ(b.min_clearance, e.min_clearance);
  for (int k = 0; k < skeleton_.coordinate_count(); ++k)
    EXPECT_NEAR(gb[k], ge[k], 1e-9 * std::max(1.0, ge.cwiseAbs().maxCoeff())) << "coordinate " << k;
}

TEST_F(BroadPhaseTest, ReusedFarPairsStayWithinTheStatedErrorAndReportLowerBounds) {
  const RepulsiveEnergy exact(skeleton_, body_), broad(skeleton_, body_, options_);
  std::mt19937 rng(22);
  VecX q = start_;
  broad.evaluate(q);
  const double relative = options_.epsilon / (1.0 - options_.epsilon);
  int reused = 0;
  for (int i = 0; i < 40; ++i) {
    q = nudged(q, rng, 0.01);
    std::vector<double> ce, cb;
    const EnergySample e = exact.evaluate(q, &ce);
    const int before = broad.snapshots();
    const EnergySample b = broad.evaluate(q, &cb);
    if (!std::isfinite(e.energy)) break;
    if (broad.snapshots() == before) ++reused;
    // Only far terms may differ, each by at most `relative` of itself: of the total at most that much.
    EXPECT_LE(std::abs(b.energy - e.energy), relative * e.energy) << "step " << i;
    EXPECT_LE(b.min_clearance, e.min_clearance) << "step " << i;
    for (size_t p = 0; p < ce.size(); ++p) EXPECT_LE(cb[p], ce[p]) << "pair " << p << ", step " << i;
  }
  EXPECT_GT(reused, 10) << "small moves should reuse the snapshot";
}

TEST_F(BroadPhaseTest, AMoveBeyondTheBoundIsEvaluatedExactly) {
  const RepulsiveEnergy exact(skeleton_, body_), broad(skeleton_, body_, options_);
  broad.evaluate(start_);
  std::mt19937 rng(23);
  VecX far_away;
  do far_away = testing::random_clear_pose(skeleton_, body_, rng, 0.01);
  while ((far_away - start_).cwiseAbs().maxCoeff() < 0.5);
  const EnergySample b = broad.evaluate(far_away);
  EXPECT_EQ(broad.snapshots(), 2);
  EXPECT_NEAR(b.energy, exact.evaluate(far_away).energy, 1e-12 * b.energy);
}

TEST_F(BroadPhaseTest, AnUnfoldWithTheBroadPhaseStaysCertifiedAndLowersTheExactEnergy) {
  UnfoldOptions options;
  options.broad_phase = options_;
  const UnfoldResult r = unfold(skeleton_, body_, start_, options);
  ASSERT_GT(r.path.size(), 10u);
  EXPECT_TRUE(check_path(skeleton_, body_, r.path).intersection_free);
  const RepulsiveEnergy exact(skeleton_, body_);
  EXPECT_LT(exact.evaluate(r.path.back()).energy, exact.evaluate(r.path.front()).energy);
}

// A walk switches the broad phase on by itself from auto_from_pairs pairs up: at that count its
// path is the one asked for with the broad phase on, one pair short of it the exact one.
TEST_F(BroadPhaseTest, WalksTurnTheBroadPhaseOnFromTheAutomaticPairCount) {
  const int pairs = static_cast<int>(body_.pairs.size());
  auto walk = [&](bool enabled, int auto_from_pairs) {
    UnfoldOptions options;
    options.broad_phase = options_;
    options.broad_phase.enabled = enabled;
    options.broad_phase.auto_from_pairs = auto_from_pairs;
    return unfold(skeleton_, body_, start_, options).path;
  };
  const std::vector<VecX> exact = walk(false, 0), broad = walk(true, 0);
  ASSERT_GT(exact.size(), 10u);
  const bool walks_differ = exact.size() != broad.size() || exact.back() != broad.back();
  ASSERT_TRUE(walks_differ) << "the broad phase must change this walk for the test to tell them apart";
  const std::vector<VecX> at_count = walk(false, pairs), short_of_it = walk(false, pairs + 1);
  EXPECT_EQ(at_count.size(), broad.size());
  EXPECT_TRUE(at_count.back() == broad.back());
  EXPECT_EQ(short_of_it.size(), exact.size());
  EXPECT_TRUE(short_of_it.back() == exact.back());
  BroadPhase asked;
  asked.auto_from_pairs = pairs;
  EXPECT_TRUE(unfold_broad_phase(asked, body_).enabled);
  asked.auto_from_pairs = 0;
  EXPECT_FALSE(unfold_broad_phase(asked, body_).enabled);
}

}  // namespace
}  // namespace untangle::solver

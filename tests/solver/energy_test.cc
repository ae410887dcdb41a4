#include "solver/energy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "rig/forward_kinematics.h"
#include "rig/human_limits.h"
#include "support/test_rig.h"

namespace untangle::solver {
namespace {

class EnergyTest : public ::testing::Test {
 protected:
  rig::Skeleton skeleton_ = testing::make_humanoid();
  rig::Body body_ = rig::build_body(skeleton_);
};

TEST_F(EnergyTest, EnergyIsTheSumOfInverseClearances) {
  std::mt19937 rng(6);
  const VecX q = testing::random_clear_pose(skeleton_, body_, rng);
  rig::JointFrames frames;
  rig::forward_kinematics(skeleton_, q, frames);
  double expected = 0.0, least = 1e9;
  for (const rig::SegmentPair& p : body_.pairs) {
    const double d = rig::pair_clearance(body_, frames, p);
    expected += 1.0 / d;
    least = std::min(least, d);
  }
  const EnergySample s = RepulsiveEnergy(skeleton_, body_).evaluate(q);
  EXPECT_NEAR(s.energy, expected, 1e-9 * expected);
  EXPECT_NEAR(s.min_clearance, least, 1e-12);
}

void expect_gradient_matches_finite_differences(const RepulsiveEnergy& energy, const rig::Skeleton& skeleton,
                                                const VecX& q, double h = 1e-6) {
  VecX gradient;
  energy.evaluate_with_gradient(q, gradient);
  for (int k = 0; k < skeleton.coordinate_count(); ++k) {
    if (!skeleton.is_free(k)) {
      EXPECT_EQ(gradient[k], 0.0);
      continue;
    }
    VecX qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    const double fd = (energy.evaluate(qp).energy - energy.evaluate(qm).energy) / (2 * h);
    EXPECT_NEAR(gradient[k], fd, 1e-5 * std::max(1.0, std::abs(fd))) << "coordinate " << k;
  }
}

TEST_F(EnergyTest, AnalyticGradientMatchesCentralDifferencesOnRandomPoses) {
  std::mt19937 rng(7);
  const RepulsiveEnergy energy(skeleton_, body_);
  for (int i = 0; i < 8; ++i) expect_gradient_matches_finite_differences(energy, skeleton_, testing::random_clear_pose(skeleton_, body_, rng, 0.01));
}

TEST_F(EnergyTest, AnalyticGradientMatchesWithAnatomicalAxes) {
  // Human limits turn every joint's coordinates into an anatomical frame (Joint::axes): the
  // gradient must follow the turned axes.
  std::vector<rig::Joint> joints = skeleton_.joints();
  for (rig::Joint& j : joints) {
    j.has_limits = false;
    j.limits = {};
  }
  const rig::Skeleton bare(joints, skeleton_.root_frame());
  rig::apply_human_limits(bare, rig::recognise_humanoid(bare), joints);
  // The tips (HeadEnd, ...) stay free, which the pose sampler cannot draw from; they move nothing.
  for (rig::Joint& j : joints)
    if (!j.has_limits) j.limits = {rig::AngleRange{0, 0}, rig::AngleRange{0, 0}, rig::AngleRange{0, 0}};
  const rig::Skeleton human(joints, skeleton_.root_frame());
  int turned = 0;
  for (int j = 0; j < human.joint_count(); ++j) turned += human.has_turned_axes(j) ? 1 : 0;
  ASSERT_GT(turned, 10);
  const rig::Body body = rig::build_body(human);
  const RepulsiveEnergy energy(human, body);
  std::mt19937 rng(8);
  for (int i = 0; i < 4; ++i)
    expect_gradient_matches_finite_differences(energy, human, testing::random_clear_pose(human, body, rng, 0.01));
}

TEST_F(EnergyTest, AnalyticGradientMatchesNearParallelLimbs) {
  // Both arms reaching forward side by side, and the legs hanging straight: left and right limbs
  // run 1 mrad off parallel, where the closest points slide along the segments. (Exactly parallel
  // segments make the distance a kink; there any closest pair gives a valid subgradient.)
  VecX q = rig::rest_pose(skeleton_);
  q[3 * skeleton_.find("LeftArm") + 1] = -90.0 * kDegToRad + 0.001;
  q[3 * skeleton_.find("RightArm") + 1] = 90.0 * kDegToRad;
  q[3 * skeleton_.find("LeftUpLeg") + 2] = 0.001;
  const RepulsiveEnergy energy(skeleton_, body_);
  ASSERT_GT(energy.evaluate(q).min_clearance, 0.0);
  // Near parallel the distance curves sharply: a shorter difference step keeps truncation small.
  expect_gradient_matches_finite_differences(energy, skeleton_, q, 1e-7);
}

// clearances_of places only the joints its pairs need: each listed pair's clearance is bit for bit
// the full evaluation's, the others keep what they held, and a full evaluation after it (its frames
// partly stale) is still the full evaluation.
TEST_F(EnergyTest, ClearancesOfAFewPairsAreTheFullEvaluationsOwn) {
  std::mt19937 rng(11);
  const RepulsiveEnergy energy(skeleton_, body_);
  const VecX before = testing::random_clear_pose(skeleton_, body_, rng);
  const VecX q = testing::random_clear_pose(skeleton_, body_, rng);
  std::vector<double> full;
  energy.evaluate(q, &full);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(body_.pairs.size()) - 1);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> partial;
    energy.evaluate(before, &partial);
    const std::vector<double> kept = partial;
    std::vector<int> pairs;
    for (int k = 0; k < 1 + trial % 4; ++k) pairs.push_back(pick(rng));
    const EnergySample s = energy.clearances_of(q, pairs, partial);
    double least = std::numeric_limits<double>::infinity();
    for (size_t p = 0; p < full.size(); ++p) {
      const bool listed = std::find(pairs.begin(), pairs.end(), static_cast<int>(p)) != pairs.end();
      EXPECT_EQ(partial[p], listed ? full[p] : kept[p]) << "pair " << p;
      if (listed) least = std::min(least, full[p]);
    }
    EXPECT_EQ(s.min_clearance, least);
    std::vector<double> again;
    energy.evaluate(q, &again);
    EXPECT_EQ(again, full);
  }
}

// Posing by local rotations (what keyed checks do with a key's quaternions) is posing by the
// coordinates those rotations have: the same clearances to rounding, for all pairs or a few.
TEST_F(EnergyTest, PosingByRotationsMatchesPosingByCoordinates) {
  std::mt19937 rng(12);
  const RepulsiveEnergy energy(skeleton_, body_);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(body_.pairs.size()) - 1);
  for (int trial = 0; trial < 10; ++trial) {
    const VecX q = testing::random_clear_pose(skeleton_, body_, rng);
    std::vector<Quat> local(skeleton_.joint_count());
    for (int j = 0; j < skeleton_.joint_count(); ++j)
      local[j] = rig::local_rotation(skeleton_.joint(j), q.segment<3>(3 * j));
    std::vector<double> by_coordinates, by_rotations;
    const EnergySample a = energy.evaluate(q, &by_coordinates);
    const EnergySample b = energy.evaluate_rotations(local, &by_rotations);
    EXPECT_NEAR(a.energy, b.energy, 1e-9 * a.energy);
    EXPECT_NEAR(b.min_clearance, a.min_clearance, 1e-12);
    EXPECT_NEAR(by_coordinates[b.closest_pair], a.min_clearance, 1e-12);  // pairs can tie to rounding
    for (size_t p = 0; p < by_coordinates.size(); ++p) EXPECT_NEAR(by_coordinates[p], by_rotations[p], 1e-12);
    const std::vector<int> pairs{pick(rng), pick(rng)};
    std::vector<double> few(body_.pairs.size(), -1.0);
    energy.clearances_of_rotations(local, pairs, few);
    for (int p : pairs) EXPECT_NEAR(few[p], by_coordinates[p], 1e-12);
  }
}

TEST_F(EnergyTest, TouchingPoseHasInfiniteEnergy) {
  VecX q = rig::rest_pose(skeleton_);
  q[3 * skeleton_.find("LeftArm") + 2] = kPi;  // the left arm turned back through the neck
  const EnergySample s = RepulsiveEnergy(skeleton_, body_).evaluate(q);
  EXPECT_LE(s.min_clearance, 0.0);
  EXPECT_TRUE(std::isinf(s.energy));
}

}  // namespace
}  // namespace untangle::solver

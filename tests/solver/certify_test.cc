#include "solver/certify.h"

#include <gtest/gtest.h>

#include <random>

#include "rig/forward_kinematics.h"
#include "support/test_rig.h"

namespace untangle::solver {
namespace {

class CertifyTest : public ::testing::Test {
 protected:
  rig::Skeleton skeleton_ = testing::make_humanoid();
  rig::Body body_ = rig::build_body(skeleton_);
  RepulsiveEnergy energy_{skeleton_, body_};
  ClearanceBound bound_{skeleton_, body_};

  // `a` with every free coordinate moved by `by` radians, kept within its limits.
  VecX shifted(const VecX& a, double by) const {
    VecX b = a;
    for (int k = 0; k < b.size(); ++k)
      if (skeleton_.is_free(k)) b[k] = std::clamp(a[k] + by, skeleton_.lower(k), skeleton_.upper(k));
    return b;
  }
};

// The property the solver relies on: along a certified fraction of any step, no pair loses more
// than `keep` of its clearance, checked by dense sampling.
TEST_F(CertifyTest, CertifiedStepsNeverEatMoreThanTheirShareOfClearance) {
  std::mt19937 rng(9);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const VecX q = testing::random_clear_pose(skeleton_, body_, rng);
    VecX dq(skeleton_.coordinate_count());
    for (int k = 0; k < dq.size(); ++k) dq[k] = skeleton_.is_free(k) ? 0.5 * n(rng) : 0.0;
    std::vector<double> c0;
    energy_.evaluate(q, &c0);
    const double s = certified_fraction(bound_, skeleton_, c0, dq, 0.5);
    ASSERT_GT(s, 0.0);
    std::vector<double> c;
    for (int i = 1; i <= 50; ++i) {
      energy_.evaluate(q + (s * i / 50.0) * dq, &c);
      for (size_t p = 0; p < c.size(); ++p) ASSERT_GE(c[p], 0.5 * c0[p] - 1e-12) << "trial " << trial;
    }
  }
}

// Both keys clear, the middle goes through the body: a check at the keys alone would pass.
TEST_F(CertifyTest, FindsAPenetrationBetweenTwoClearKeys) {
  // The left arm reaches forward across the body, once below the right arm (pointing forward),
  // once above it: straight between the two, the left hand passes through the right forearm.
  VecX a = rig::rest_pose(skeleton_), b = a;
  const int left = skeleton_.find("LeftArm"), right = skeleton_.find("RightArm");
  a.segment<3>(3 * left) = Vec3(0, -120, -20) * kDegToRad;
  b.segment<3>(3 * left) = Vec3(0, -120, 20) * kDegToRad;
  a[3 * right + 1] = b[3 * right + 1] = 90.0 * kDegToRad;
  ASSERT_GT(energy_.evaluate(a).min_clearance, 0.0);
  ASSERT_GT(energy_.evaluate(b).min_clearance, 0.0);
  const MotionCheck straight = check_path(skeleton_, body_, {a, b});
  EXPECT_FALSE(straight.intersection_free);
  EXPECT_GT(straight.first_contact_time, 0.0);
  EXPECT_LT(straight.first_contact_time, 1.0);
  EXPECT_GE(straight.contact_pair, 0);
}

TEST_F(CertifyTest, KeyedSlerpAndStraightStepsAgreeOnSmallClearMotions) {
  std::mt19937 rng(10);
  const VecX a = testing::random_clear_pose(skeleton_, body_, rng, 0.02);
  const VecX b = shifted(a, 0.02);
  ASSERT_GT(energy_.evaluate(b).min_clearance, 0.0);
  rig::KeyedMotion keys;
  keys.times = {0.0, 1.0};
  for (const VecX* q : {&a, static_cast<const VecX*>(&b)}) {
    std::vector<Quat> local;
    for (int j = 0; j < skeleton_.joint_count(); ++j)
      local.push_back(rig::local_rotation(skeleton_.joint(j), q->segment<3>(3 * j)));
    keys.rotation.push_back(local);
  }
  const MotionCheck keyed = check_keyed_motion(skeleton_, body_, keys);
  const MotionCheck path = check_path(skeleton_, body_, {a, b});
  EXPECT_TRUE(keyed.intersection_free);
  EXPECT_TRUE(path.intersection_free);
  EXPECT_NEAR(keyed.min_clearance, path.min_clearance, 2e-3);
}

TEST_F(CertifyTest, MarginTurnsAGrazeIntoAFailure) {
  std::mt19937 rng(11);
  const VecX q = testing::random_clear_pose(skeleton_, body_, rng, 0.01);
  const double least = energy_.evaluate(q).min_clearance;
  EXPECT_TRUE(check_path(skeleton_, body_, {q, q}, 0.5 * least).intersection_free);
  EXPECT_FALSE(check_path(skeleton_, body_, {q, q}, 2.0 * least).intersection_free);
}

// A motion whose check bisects at all stops undecided at a budget of one pose, at once when its
// caller says stop, and is decided as before with the default budget: a stop is never "clear".
TEST_F(CertifyTest, BudgetStopsAreUndecidedNeverClear) {
  std::mt19937 rng(12);
  const VecX a = testing::random_clear_pose(skeleton_, body_, rng, 0.02);
  const VecX b = shifted(a, 0.3);
  const MotionChecker checker(skeleton_, body_);
  const MotionCheck full = checker.check_path({a, b});
  ASSERT_TRUE(full.decided());
  ASSERT_GT(full.checked_instants, 3);  // the keys and more than one bisection pose

  CheckBudget one;
  one.poses_per_interval = 1;
  const MotionCheck cut = checker.check_path({a, b}, 0.0, one);
  EXPECT_EQ(cut.stop, CheckStop::kBudget);
  EXPECT_FALSE(cut.decided());
  EXPECT_FALSE(cut.intersection_free);
  EXPECT_EQ(cut.stop_t0, 0.0);
  EXPECT_EQ(cut.stop_t1, 1.0);
  EXPECT_EQ(cut.checked_instants, 3);  // two keys and the one pose of the budget
  EXPECT_GE(cut.contact_pair, 0);

  CheckBudget stopped;
  stopped.keep_going = [] { return false; };
  const MotionCheck halted = checker.check_path({a, b}, 0.0, stopped);
  EXPECT_EQ(halted.stop, CheckStop::kStopped);
  EXPECT_EQ(halted.checked_instants, 2);  // the keys only
}

}  // namespace
}  // namespace untangle::solver

#include "solver/certify.h"

#include <gtest/gtest.h>

#include <algorithm>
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

  // The right arm pointing forward, the left arm reaching forward across the body at `elevation`
  // degrees (negative: below the right arm): between two elevations of opposite sign the left hand
  // passes through the right forearm.
  VecX left_arm_across(double elevation) const {
    VecX q = rig::rest_pose(skeleton_);
    q.segment<3>(3 * skeleton_.find("LeftArm")) = Vec3(0, -120, elevation) * kDegToRad;
    q[3 * skeleton_.find("RightArm") + 1] = 90.0 * kDegToRad;
    return q;
  }

  // `a` with every free coordinate moved by `by` radians, kept within its limits.
  VecX shifted(const VecX& a, double by) const {
    VecX b = a;
    for (int k = 0; k < b.size(); ++k)
      if (skeleton_.is_free(k)) b[k] = std::clamp(a[k] + by, skeleton_.lower(k), skeleton_.upper(k));
    return b;
  }
};

// A pair's bound is the sum, over the joints below its two segments' lowest common ancestor, of
// each joint's turn times how far the segment's axis reaches from it (certify.h). Written out here
// joint by joint: every pair's bound at once and one pair's alone agree with it and with each other
// to the bit.
TEST_F(CertifyTest, PairBoundsSumTheJointsBelowEachPairsCommonAncestor) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 0.2);
  std::vector<double> turn(skeleton_.joint_count()), bounds;
  for (double& t : turn) t = u(rng);
  bound_.pair_bounds(turn, bounds);
  ASSERT_EQ(bounds.size(), body_.pairs.size());
  auto reach = [&](int from, const rig::Segment& s) {  // joint `from`'s origin to the axis' far end, along the bones
    double length = s.end.norm();
    for (int j = s.joint; j != from; j = skeleton_.joint(j).parent) length += skeleton_.joint(j).offset.norm();
    return length;
  };
  for (size_t p = 0; p < body_.pairs.size(); ++p) {
    const rig::Segment& a = body_.segments[body_.pairs[p].a];
    const rig::Segment& b = body_.segments[body_.pairs[p].b];
    double expected = 0.0;
    for (const rig::Segment* s : {&a, &b})
      for (int j = s->joint; !(skeleton_.is_ancestor_or_self(j, a.joint) && skeleton_.is_ancestor_or_self(j, b.joint));
           j = skeleton_.joint(j).parent)
        expected += turn[j] * reach(j, *s);
    EXPECT_NEAR(bounds[p], expected, 1e-12) << "pair " << p << ": " << a.name << ", " << b.name;
    EXPECT_EQ(bounds[p], bound_.pair_bound(static_cast<int>(p), turn)) << "pair " << p;
  }
}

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

// The solver's step (certified_step): a look-ahead past the fraction the start certifies is taken
// only when the whole step stays clear and keeps every pair above (1 - keep) of its clearance;
// without a look-ahead the step is exactly that fraction.
TEST_F(CertifyTest, CertifiedStepLooksAheadOnlyWhereTheWholeStepStaysClear) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  const MotionChecker checker(skeleton_, body_);
  int looked_ahead = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const VecX q = testing::random_clear_pose(skeleton_, body_, rng);
    VecX dq(skeleton_.coordinate_count());
    for (int k = 0; k < dq.size(); ++k) dq[k] = skeleton_.is_free(k) ? 0.3 * n(rng) : 0.0;
    std::vector<double> c0;
    VecX gradient;
    const double e0 = energy_.evaluate_with_gradient(q, gradient, &c0).energy;
    // Downhill, as the walks step: a look-ahead that raises the energy is refused.
    if (dq.dot(gradient) > 0.0) dq = -dq;
    const double safe = certified_fraction(bound_, skeleton_, c0, dq, 0.5);

    LookAhead none(1.0);
    StepEnd plain;
    EXPECT_EQ(certified_step(energy_, checker, q, c0, e0, dq, 0.5, plain, none), safe);

    LookAhead look;
    StepEnd end;
    const double taken = certified_step(energy_, checker, q, c0, e0, dq, 0.5, end, look);
    ASSERT_GE(taken, safe);
    EXPECT_LE(taken, 1.0);
    EXPECT_TRUE(end.q.isApprox(q + taken * dq));
    std::vector<double> c;
    EXPECT_DOUBLE_EQ(end.sample.energy, energy_.evaluate(end.q, &c).energy) << "end is evaluated at its own pose";
    if (taken == safe) continue;
    ++looked_ahead;
    EXPECT_LE(end.sample.energy, e0);
    for (size_t p = 0; p < c.size(); ++p) EXPECT_GE(c[p], 0.5 * c0[p]) << "trial " << trial;
    for (int i = 1; i < 100; ++i) {
      energy_.evaluate(q + (taken * i / 100.0) * dq, &c);
      ASSERT_GT(*std::min_element(c.begin(), c.end()), 0.0) << "trial " << trial << " at " << i;
    }
  }
  EXPECT_GT(looked_ahead, 0) << "some random steps go further than their start certifies";
}

// A refused look-ahead halves the next one's reach; a taken one doubles it back, up to the most.
TEST_F(CertifyTest, ALookAheadThatRaisesTheEnergyIsRefusedAndTheNextOneReachesLess) {
  std::mt19937 rng(12);
  const MotionChecker checker(skeleton_, body_);
  const VecX q = testing::random_clear_pose(skeleton_, body_, rng, 0.01);
  std::vector<double> c0;
  VecX gradient;
  const double e0 = energy_.evaluate_with_gradient(q, gradient, &c0).energy;
  const VecX uphill = gradient.normalized() * 0.5;
  const double safe = certified_fraction(bound_, skeleton_, c0, uphill, 0.5);
  ASSERT_LT(safe, 1.0) << "the fixture's pose is close enough that the start certifies part of the step";
  LookAhead look;
  StepEnd end;
  EXPECT_EQ(certified_step(energy_, checker, q, c0, e0, uphill, 0.5, end, look), safe);
  EXPECT_EQ(look.factor, 0.5 * kLookAhead);
  const VecX downhill = -uphill;
  const double safe_down = certified_fraction(bound_, skeleton_, c0, downhill, 0.5);
  const double taken = certified_step(energy_, checker, q, c0, e0, downhill, 0.5, end, look);
  ASSERT_GT(taken, safe_down) << "down the energy, away from the closest limbs, the look-ahead is taken";
  EXPECT_EQ(look.factor, kLookAhead);
}

// Both keys clear, the middle goes through the body: a check at the keys alone would pass.
TEST_F(CertifyTest, FindsAPenetrationBetweenTwoClearKeys) {
  // Once below the right arm, once above it: straight between the two, the left hand passes
  // through the right forearm.
  const VecX a = left_arm_across(-20), b = left_arm_across(20);
  ASSERT_GT(energy_.evaluate(a).min_clearance, 0.0);
  ASSERT_GT(energy_.evaluate(b).min_clearance, 0.0);
  const MotionCheck straight = check_path(skeleton_, body_, {a, b});
  EXPECT_FALSE(straight.intersection_free);
  EXPECT_GT(straight.first_contact_time, 0.0);
  EXPECT_LT(straight.first_contact_time, 1.0);
  EXPECT_GE(straight.contact_pair, 0);
}

// A step that is a share of a longer one is checked with that share of the longer step's bounds
// (the look-ahead's form): through the body it is refused, as when its own bounds are summed, and
// a clear share is certified as by its own bounds.
TEST_F(CertifyTest, AShareOfAStepIsCheckedWithThatShareOfItsBounds) {
  // The left arm crosses the right forearm early in the step (from 20 degrees below it to 60
  // above): the bisection's first pose, half way, is clear.
  const VecX a = left_arm_across(-20), b = left_arm_across(60);
  const MotionChecker checker(skeleton_, body_);
  std::vector<double> ca, cb, cm, bounds;
  ASSERT_GT(energy_.evaluate(a, &ca).min_clearance, 0.0);
  ASSERT_GT(energy_.evaluate(b, &cb).min_clearance, 0.0);
  ASSERT_GT(energy_.evaluate(a + 0.5 * (b - a)).min_clearance, 0.0);
  ASSERT_FALSE(checker.step_clear(a, ca, b, cb, 0.0));
  const VecX longer = 4.0 * (b - a);  // b - a is a quarter of it
  checker.step_bounds(longer, bounds);
  EXPECT_FALSE(checker.step_clear(a, ca, b, cb, 0.0, bounds, 0.25));

  // The first tenth of the way, short of the forearm: clear, and certified with a tenth of the
  // whole way's bounds as with its own, which are a tenth of the whole way's.
  const VecX near = a + 0.1 * (b - a);
  ASSERT_GT(energy_.evaluate(near, &cm).min_clearance, 0.0);
  checker.step_bounds(b - a, bounds);
  EXPECT_TRUE(checker.step_clear(a, ca, near, cm, 0.0, bounds, 0.1));
  EXPECT_TRUE(checker.step_clear(a, ca, near, cm, 0.0));
  std::vector<double> own;
  checker.step_bounds(near - a, own);
  for (size_t p = 0; p < own.size(); ++p) EXPECT_NEAR(own[p], 0.1 * bounds[p], 1e-12 * bounds[p]) << "pair " << p;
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

#include "solver/unfold.h"

#include <gtest/gtest.h>

#include <random>

#include "support/test_rig.h"

namespace untangle::solver {
namespace {

class UnfoldTest : public ::testing::Test {
 protected:
  // A folded start: arms crossed in front of the chest, knees up.
  VecX folded() const {
    VecX q = rig::rest_pose(skeleton_);
    auto set = [&](const char* joint, double x, double y, double z) {
      const int j = skeleton_.find(joint);
      q.segment<3>(3 * j) = Vec3(x, y, z) * kDegToRad;
    };
    set("LeftArm", 0, -80, -40);
    set("LeftForeArm", 0, -120, 0);
    set("RightArm", 0, 75, -20);
    set("RightForeArm", 0, 120, 0);
    set("LeftUpLeg", -80, 0, 10);
    set("LeftLeg", 100, 0, 0);
    set("RightUpLeg", -60, 0, -10);
    set("RightLeg", 90, 0, 0);
    return q;
  }
  rig::Skeleton skeleton_ = testing::make_humanoid();
  rig::Body body_ = rig::build_body(skeleton_);
};

TEST_F(UnfoldTest, EnergyNeverRisesAndEveryStepIsCertified) {
  const VecX start = folded();
  ASSERT_GT(RepulsiveEnergy(skeleton_, body_).evaluate(start).min_clearance, 0.0);
  const UnfoldResult r = unfold(skeleton_, body_, start);
  ASSERT_GT(r.path.size(), 10u);
  EXPECT_NE(r.reason, StopReason::kRunning);
  EXPECT_NE(r.reason, StopReason::kTouching);
  for (size_t k = 1; k < r.energy.size(); ++k) EXPECT_LT(r.energy[k], r.energy[k - 1]) << k;
  EXPECT_LT(r.energy.back(), 0.9 * r.energy.front());
  EXPECT_TRUE(check_path(skeleton_, body_, r.path).intersection_free);
  for (const VecX& q : r.path)
    for (int k = 0; k < q.size(); ++k)
      if (skeleton_.is_free(k)) {
        EXPECT_GE(q[k], skeleton_.lower(k) - 1e-12);
        EXPECT_LE(q[k], skeleton_.upper(k) + 1e-12);
      }
}

TEST_F(UnfoldTest, SameInputGivesTheSameMotionBitForBit) {
  const UnfoldResult a = unfold(skeleton_, body_, folded());
  const UnfoldResult b = unfold(skeleton_, body_, folded());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t k = 0; k < a.path.size(); ++k) EXPECT_TRUE((a.path[k].array() == b.path[k].array()).all());
}

TEST_F(UnfoldTest, PinnedJointStaysWhereItWasPinned) {
  const VecX start = folded();
  const int foot = skeleton_.find("LeftFoot");
  UnfoldOptions options;
  options.pins = {{foot, rig::joint_positions(skeleton_, start)[foot]}};
  const UnfoldResult r = unfold(skeleton_, body_, start, options);
  ASSERT_GT(r.path.size(), 10u);
  double drift = 0.0;
  for (const VecX& q : r.path) drift = std::max(drift, (rig::joint_positions(skeleton_, q)[foot] - options.pins[0].target).norm());
  EXPECT_LT(drift, 0.01);
  // Without the pin, the foot does move.
  const UnfoldResult free = unfold(skeleton_, body_, start);
  EXPECT_GT((rig::joint_positions(skeleton_, free.path.back())[foot] - options.pins[0].target).norm(), 0.02);
}

TEST_F(UnfoldTest, AnIntersectingStartIsReportedNotWalked) {
  VecX q = rig::rest_pose(skeleton_);
  q[3 * skeleton_.find("LeftArm") + 2] = kPi;  // the left arm turned back through the neck
  const UnfoldResult r = unfold(skeleton_, body_, q);
  EXPECT_EQ(r.reason, StopReason::kTouching);
  EXPECT_EQ(r.path.size(), 1u);
}

// keep_going is asked before every step: the caller's bound (untangle-cli's time limit) ends the
// walk where it stands, and says so.
TEST_F(UnfoldTest, KeepGoingStopsTheWalk) {
  int asked = 0;
  UnfoldOptions options;
  options.keep_going = [&asked] { return ++asked <= 5; };
  const UnfoldResult r = unfold(skeleton_, body_, folded(), options);
  EXPECT_EQ(r.reason, StopReason::kStopped);
  EXPECT_EQ(r.path.size(), 6u);  // the start and five steps
  EXPECT_EQ(asked, 6);
}

}  // namespace
}  // namespace untangle::solver

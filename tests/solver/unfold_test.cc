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

TEST_F(UnfoldTest, UntangleStopsAsSoonAsEveryPairIsClearByTheMargin) {
  const VecX start = folded();
  const double start_clearance = RepulsiveEnergy(skeleton_, body_).evaluate(start).min_clearance;
  const UnfoldResult full = unfold(skeleton_, body_, start);
  const double reachable = full.clearance.back();
  ASSERT_GT(reachable, start_clearance);
  UnfoldOptions options;
  options.until_clear = 0.5 * (start_clearance + reachable);
  const UnfoldResult r = unfold(skeleton_, body_, start, options);
  EXPECT_EQ(r.reason, StopReason::kClear);
  EXPECT_GE(r.clearance.back(), options.until_clear);
  // The first state clear by the margin ends the walk: every earlier one was not.
  for (size_t k = 0; k + 1 < r.clearance.size(); ++k) EXPECT_LT(r.clearance[k], options.until_clear) << k;
  EXPECT_LT(r.path.size(), full.path.size());
  EXPECT_NE(stop_reason_sentence(r.reason, options).find("clear by at least"), std::string::npos);
}

TEST_F(UnfoldTest, AStartAlreadyClearByTheMarginDoesNotMove) {
  UnfoldOptions options;
  options.until_clear = 0.001;
  const VecX start = rig::rest_pose(skeleton_);
  ASSERT_GT(RepulsiveEnergy(skeleton_, body_).evaluate(start).min_clearance, options.until_clear);
  const UnfoldResult r = unfold(skeleton_, body_, start, options);
  EXPECT_EQ(r.reason, StopReason::kClear);
  EXPECT_EQ(r.path.size(), 1u);
}

TEST_F(UnfoldTest, OnlyTheMovableCoordinatesMove) {
  // "Untangle the selection only": the left leg unfolds, everything else holds still.
  const VecX start = folded();
  UnfoldOptions options;
  options.projection.movable.assign(skeleton_.coordinate_count(), false);
  for (const char* name : {"LeftUpLeg", "LeftLeg"})
    for (int a = 0; a < 3; ++a) options.projection.movable[3 * skeleton_.find(name) + a] = true;
  const UnfoldResult r = unfold(skeleton_, body_, start, options);
  ASSERT_GT(r.path.size(), 2u);
  const VecX& end = r.path.back();
  for (int k = 0; k < end.size(); ++k)
    if (!options.projection.movable[k]) EXPECT_NEAR(end[k], start[k], 1e-12) << k;
  EXPECT_GT((end - start).norm(), 0.01);
}

TEST_F(UnfoldTest, EveryStopReasonHasASentence) {
  for (StopReason reason : {StopReason::kConverged, StopReason::kLimitsReached, StopReason::kStuck,
                            StopReason::kIterationCap, StopReason::kTouching, StopReason::kClear}) {
    const std::string sentence = stop_reason_sentence(reason, UnfoldOptions{});
    EXPECT_GT(sentence.size(), 20u) << stop_reason_name(reason);
  }
  EXPECT_NE(stop_reason_sentence(StopReason::kLimitsReached, {}).find("limit or a pin"), std::string::npos);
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

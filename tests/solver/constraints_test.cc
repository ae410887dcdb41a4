#include "solver/constraints.h"

#include <gtest/gtest.h>

#include <random>

#include "support/test_rig.h"

namespace untangle::solver {
namespace {

class ConstraintsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::mt19937 rng(8);
    q_ = testing::random_clear_pose(skeleton_, body_, rng);
    rig::forward_kinematics(skeleton_, q_, frames_);
    std::normal_distribution<double> n(0.0, 1.0);
    step_ = VecX(skeleton_.coordinate_count());
    for (int k = 0; k < step_.size(); ++k) step_[k] = 0.01 * n(rng);
  }
  rig::Skeleton skeleton_ = testing::make_humanoid();
  rig::Body body_ = rig::build_body(skeleton_);
  VecX q_, step_;
  rig::JointFrames frames_;
};

TEST_F(ConstraintsTest, CoordinatesThatNeverMoveStayPut) {
  const Projection p = project_step(skeleton_, frames_, q_, step_, {}, nullptr);
  for (int k = 0; k < skeleton_.coordinate_count(); ++k)
    if (!skeleton_.is_free(k)) EXPECT_EQ(p.step[k], 0.0);
}

TEST_F(ConstraintsTest, PinnedJointMovesOnlyByTheDriftCorrection) {
  const int hand = skeleton_.find("LeftHand");
  const Vec3 drift(0.01, -0.02, 0.005);
  const std::vector<Pin> pins{{hand, frames_.position[hand] - drift}};
  ProjectionOptions options;
  const Projection p = project_step(skeleton_, frames_, q_, step_, pins, nullptr, options);
  const Vec3 moved = position_jacobian(skeleton_, frames_, hand) * p.step;
  EXPECT_LT((moved + options.alpha * drift).norm(), 1e-10);
  EXPECT_GT(p.step.norm(), 0.1 * step_.norm());  // other joints still move
}

TEST_F(ConstraintsTest, CoordinatesAtALimitAreNotPushedFurther) {
  const int knee = 3 * skeleton_.find("LeftLeg");  // x in [0, 150] deg
  q_[knee] = skeleton_.upper(knee);
  rig::forward_kinematics(skeleton_, q_, frames_);
  step_[knee] = 0.05;
  const Projection p = project_step(skeleton_, frames_, q_, step_, {}, nullptr);
  EXPECT_EQ(p.step[knee], 0.0);
  EXPECT_GE(p.active_limits, 1);
  step_[knee] = -0.05;  // back inside is allowed
  EXPECT_LT(project_step(skeleton_, frames_, q_, step_, {}, nullptr).step[knee], 0.0);
}

TEST_F(ConstraintsTest, EnergyRowTurnsAnUphillStepDownhill) {
  VecX gradient = VecX::Zero(skeleton_.coordinate_count());
  for (int k = 0; k < gradient.size(); ++k)
    if (skeleton_.is_free(k)) gradient[k] = std::sin(1.0 + k);
  const VecX uphill = 0.2 * gradient + step_;
  ASSERT_GT(uphill.dot(gradient), 0.0);
  const Projection p = project_step(skeleton_, frames_, q_, uphill, {}, &gradient);
  EXPECT_TRUE(p.used_energy_row);
  EXPECT_LT(p.step.dot(gradient), 0.0);
}

TEST_F(ConstraintsTest, LimitFractionKeepsThePoseInsideTheLimits) {
  const double s = limit_fraction(skeleton_, q_, 300.0 * step_);
  EXPECT_GT(s, 0.0);
  EXPECT_LT(s, 1.0);
  const VecX next = q_ + s * 300.0 * step_;
  for (int k = 0; k < next.size(); ++k) {
    if (!skeleton_.is_free(k)) continue;
    EXPECT_GE(next[k], skeleton_.lower(k) - 1e-12);
    EXPECT_LE(next[k], skeleton_.upper(k) + 1e-12);
  }
}

}  // namespace
}  // namespace untangle::solver

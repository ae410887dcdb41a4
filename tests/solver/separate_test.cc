// Separation (solver/separate.h): a pose whose limbs pass through each other is brought to a target
// clearance by a small joint change that holds pins, limits and the joints that may not move.
#include "solver/separate.h"

#include <gtest/gtest.h>

#include <random>

#include "rig/forward_kinematics.h"
#include "solver/energy.h"
#include "solver/pose_drag.h"
#include "support/test_rig.h"

namespace untangle::solver {
namespace {

struct Fixture {
  rig::Skeleton skeleton = testing::make_humanoid();
  rig::Body body = rig::build_body(skeleton);
};

// The left hand pushed through the chest: a pass-through drag of the hand to the chest's centre.
VecX hand_in_chest(const Fixture& f) {
  const PoseDragger dragger(f.skeleton, f.body);
  const VecX rest = rig::rest_pose(f.skeleton);
  const std::vector<Vec3> at = rig::joint_positions(f.skeleton, rest);
  DragOptions options;
  options.collision_aware = false;
  options.iterations = 200;
  const Vec3 chest = 0.5 * (at[f.skeleton.find("Chest")] + at[f.skeleton.find("Neck")]);
  return dragger.drag(rest, f.skeleton.find("LeftHand"), chest, {}, options).pose;
}

double min_clearance(const Fixture& f, const VecX& q) {
  return RepulsiveEnergy(f.skeleton, f.body).evaluate(q).min_clearance;
}

bool within_limits(const rig::Skeleton& s, const VecX& q) {
  for (int k = 0; k < s.coordinate_count(); ++k)
    if (q[k] < s.lower(k) - 1e-9 || q[k] > s.upper(k) + 1e-9) return false;
  return true;
}

TEST(ClearanceGradients, MatchFiniteDifferences) {
  const Fixture f;
  std::mt19937 rng(7);
  const VecX q = testing::random_clear_pose(f.skeleton, f.body, rng);
  std::vector<int> pairs;
  for (int p = 0; p < static_cast<int>(f.body.pairs.size()); p += 7) pairs.push_back(p);
  rig::JointFrames frames;
  rig::forward_kinematics(f.skeleton, q, frames);
  VecX d;
  MatX rows;
  clearance_gradients(f.skeleton, f.body, frames, pairs, d, rows);
  constexpr double h = 1e-6;
  for (int k = 0; k < f.skeleton.coordinate_count(); ++k) {
    if (!f.skeleton.is_free(k)) continue;
    VecX plus = q, minus = q;
    plus[k] += h;
    minus[k] -= h;
    VecX dp, dm;
    MatX unused;
    rig::forward_kinematics(f.skeleton, plus, frames);
    clearance_gradients(f.skeleton, f.body, frames, pairs, dp, unused);
    rig::forward_kinematics(f.skeleton, minus, frames);
    clearance_gradients(f.skeleton, f.body, frames, pairs, dm, unused);
    for (size_t i = 0; i < pairs.size(); ++i)
      EXPECT_NEAR(rows(i, k), (dp[i] - dm[i]) / (2 * h), 1e-5) << "pair " << pairs[i] << " coordinate " << k;
  }
}

TEST(Separate, PushesAHandOutOfTheChestWithASmallChange) {
  const Fixture f;
  const VecX start = hand_in_chest(f);
  ASSERT_LT(min_clearance(f, start), -0.02) << "the fixture must penetrate";
  SeparationOptions options;
  const SeparationResult r = separate(f.skeleton, f.body, start, options);
  EXPECT_TRUE(r.separated) << r.iterations << " iterations, clearance " << r.min_clearance << " from "
                           << min_clearance(f, start) << ", pair " << r.worst_pair;
  EXPECT_GE(min_clearance(f, r.pose), options.target - 1e-12);
  EXPECT_DOUBLE_EQ(r.min_clearance, min_clearance(f, r.pose));
  EXPECT_TRUE(within_limits(f.skeleton, r.pose));
  // Smaller than undoing the push: the separated pose stays nearer the start than the rest pose is.
  EXPECT_LT((r.pose - start).norm(), 0.5 * start.norm()) << r.iterations;
}

TEST(Separate, HoldsPinsAndJointsThatMayNotMove) {
  const Fixture f;
  const VecX start = hand_in_chest(f);
  const std::vector<Vec3> at = rig::joint_positions(f.skeleton, start);
  SeparationOptions options;
  const int hand = f.skeleton.find("LeftHand");
  options.pins = {{f.skeleton.find("LeftFoot"), at[f.skeleton.find("LeftFoot")]},
                  {f.skeleton.find("RightFoot"), at[f.skeleton.find("RightFoot")]}};
  // Only the left arm may move.
  options.movable.assign(f.skeleton.coordinate_count(), false);
  for (const int j : drag_chain(f.skeleton, hand, DragOptions::kLimbChain))
    for (int a = 0; a < 3; ++a) options.movable[3 * j + a] = true;
  const SeparationResult r = separate(f.skeleton, f.body, start, options);
  EXPECT_TRUE(r.separated);
  for (int k = 0; k < f.skeleton.coordinate_count(); ++k)
    if (!options.movable[k]) EXPECT_EQ(r.pose[k], start[k]) << f.skeleton.joint(k / 3).name;
  const std::vector<Vec3> after = rig::joint_positions(f.skeleton, r.pose);
  for (const rig::Pin& pin : options.pins) EXPECT_LT((after[pin.joint] - pin.target).norm(), 1e-3);
}

TEST(Separate, LeavesAClearPoseAsItIs) {
  const Fixture f;
  std::mt19937 rng(3);
  const VecX q = testing::random_clear_pose(f.skeleton, f.body, rng, 0.01);
  const SeparationResult r = separate(f.skeleton, f.body, q);
  EXPECT_TRUE(r.separated);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.pose, q);
}

TEST(Separate, SaysWhenItCannotSeparate) {
  const Fixture f;
  const VecX start = hand_in_chest(f);
  SeparationOptions options;
  options.movable.assign(f.skeleton.coordinate_count(), false);  // nothing may move
  const SeparationResult r = separate(f.skeleton, f.body, start, options);
  EXPECT_FALSE(r.separated);
  EXPECT_EQ(r.pose, start);
  ASSERT_GE(r.worst_pair, 0);
  EXPECT_LT(r.min_clearance, 0.0);
}

}  // namespace
}  // namespace untangle::solver

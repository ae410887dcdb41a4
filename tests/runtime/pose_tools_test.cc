// Pose readings for the editor: which pairs touch, their names, and the closest pair a limb can
// change (the spine's own pairs sit a fixed distance apart and must not hide the limbs).
#include "runtime/pose_tools.h"

#include <gtest/gtest.h>

#include "rig/forward_kinematics.h"
#include "support/test_rig.h"

namespace untangle::runtime {
namespace {

class PoseToolsTest : public ::testing::Test {
 protected:
  int pair_of(const char* joint_a, const char* joint_b) const {
    for (std::size_t i = 0; i < body_.pairs.size(); ++i) {
      const int a = body_.segments[body_.pairs[i].a].joint, b = body_.segments[body_.pairs[i].b].joint;
      const int ja = skeleton_.find(joint_a), jb = skeleton_.find(joint_b);
      if ((a == ja && b == jb) || (a == jb && b == ja)) return int(i);
    }
    return -1;
  }
  rig::Skeleton skeleton_ = testing::make_humanoid();
  rig::Body body_ = rig::build_body(skeleton_);
  PoseTools tools_{skeleton_, body_};
};

TEST_F(PoseToolsTest, PairsOnlyTheSpineCanMoveAreNotLimbPairs) {
  const int legs = pair_of("LeftUpLeg", "RightUpLeg");
  ASSERT_GE(legs, 0);
  EXPECT_TRUE(tools_.limb_pair(legs));
  // A segment carried by the hips against one carried by the chest: only the spine between them.
  const int trunk = pair_of("Hips", "Chest");
  if (trunk >= 0) EXPECT_FALSE(tools_.limb_pair(trunk)) << tools_.pair_name(trunk);
  int limb_pairs = 0;
  for (std::size_t i = 0; i < body_.pairs.size(); ++i) limb_pairs += tools_.limb_pair(int(i));
  EXPECT_GT(limb_pairs, int(body_.pairs.size()) / 2);
}

TEST_F(PoseToolsTest, TheLimbReadingFollowsTheLimbsWhenTheTrunkPairIsCloser) {
  const VecX rest = rig::rest_pose(skeleton_);
  const PoseReading r = tools_.read(rest);
  ASSERT_GE(r.closest_limb_pair, 0);
  EXPECT_TRUE(tools_.limb_pair(r.closest_limb_pair));
  EXPECT_GE(r.limb_clearance, r.min_clearance);
  // Bring the left hand toward the right thigh: the limb reading falls with it.
  VecX q = rest;
  q[3 * skeleton_.find("LeftArm") + 2] = -0.6;
  const PoseReading closer = tools_.read(q);
  const std::vector<double> c = tools_.clearances(q);
  double least_limb = 1e9;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (tools_.limb_pair(int(i))) least_limb = std::min(least_limb, c[i]);
  EXPECT_DOUBLE_EQ(closer.limb_clearance, least_limb);
}

TEST_F(PoseToolsTest, TheSelectedLimbsReadingIsItsClosestPairWithTheRestOfTheBody) {
  VecX q = rig::rest_pose(skeleton_);
  const int arm = skeleton_.find("LeftArm");
  const auto [far_pair, far] = tools_.closest_to(q, arm);
  ASSERT_GE(far_pair, 0);
  // Swinging the arm down toward the hips: its reading falls, whatever the spine's pairs read.
  q[3 * arm + 2] = -1.2;
  const auto [near_pair, near] = tools_.closest_to(q, arm);
  EXPECT_LT(near, far);
  const std::vector<double> c = tools_.clearances(q);
  EXPECT_DOUBLE_EQ(c[near_pair], near);
  EXPECT_EQ(tools_.closest_to(q, -1).first, -1);
}

TEST_F(PoseToolsTest, TouchingPairsAreListedClosestFirstWithTheirNames) {
  VecX q = rig::rest_pose(skeleton_);
  EXPECT_TRUE(tools_.touching_pairs(q).empty());
  q[3 * skeleton_.find("LeftArm") + 2] = kPi;  // the arm turned back through the neck
  const std::vector<int> touching = tools_.touching_pairs(q);
  ASSERT_FALSE(touching.empty());
  const std::vector<double> c = tools_.clearances(q);
  for (std::size_t i = 1; i < touching.size(); ++i) EXPECT_LE(c[touching[i - 1]], c[touching[i]]);
  EXPECT_LE(c[touching.front()], 0.0);
  const std::string name = tools_.pair_name(touching.front());
  EXPECT_NE(name.find("->"), std::string::npos) << name;
  EXPECT_NE(name.find(" and "), std::string::npos) << name;
  // A margin widens the list to the nearly touching.
  EXPECT_GE(tools_.touching_pairs(q, 0.01).size(), touching.size());
}

}  // namespace
}  // namespace untangle::runtime

// The drag IK (solver/pose_drag.h): a drag moves the dragged joint's limb and nothing else, and
// the chain is the limb up to where the body branches.
#include "solver/pose_drag.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "rig/forward_kinematics.h"
#include "support/test_rig.h"

namespace untangle::solver {
namespace {

std::vector<std::string> names(const rig::Skeleton& s, const std::vector<int>& joints) {
  std::vector<std::string> out;
  for (const int j : joints) out.push_back(s.joint(j).name);
  return out;
}

TEST(DragChain, IsTheLimbUpToWhereTheBodyBranches) {
  const rig::Skeleton s = testing::make_humanoid();
  EXPECT_EQ(names(s, drag_chain(s, s.find("LeftHand"), DragOptions::kLimbChain)),
            (std::vector<std::string>{"LeftForeArm", "LeftArm"}));
  EXPECT_EQ(names(s, drag_chain(s, s.find("RightFoot"), DragOptions::kLimbChain)),
            (std::vector<std::string>{"RightLeg", "RightUpLeg"}));
  EXPECT_EQ(names(s, drag_chain(s, s.find("Head"), DragOptions::kLimbChain)), (std::vector<std::string>{"Neck"}));
  EXPECT_EQ(drag_chain(s, s.find("LeftHand"), 1).size(), 1u);
  // 0: everything above but the root (Hips never moves).
  const std::vector<int> all = drag_chain(s, s.find("LeftHand"), 0);
  EXPECT_EQ(all.back(), s.find("Spine"));
}

TEST(PoseDragger, ADragMovesOnlyTheLimbAndGetsCloser) {
  const rig::Skeleton s = testing::make_humanoid();
  const rig::Body body = rig::build_body(s);
  const PoseDragger dragger(s, body);
  const VecX q0 = rig::rest_pose(s);
  const int hand = s.find("LeftHand");
  const Vec3 start = rig::joint_positions(s, q0)[hand];
  const Vec3 target = start + Vec3(-0.1, 0.15, 0.2);
  DragOptions options;
  options.iterations = 40;
  const DragResult r = dragger.drag(q0, hand, target, {}, options);
  EXPECT_LT(r.distance, 0.5 * (target - start).norm());
  const std::vector<int> chain = drag_chain(s, hand, DragOptions::kLimbChain);
  for (int j = 0; j < s.joint_count(); ++j)
    if (std::find(chain.begin(), chain.end(), j) == chain.end())
      EXPECT_EQ(r.pose.segment<3>(3 * j), q0.segment<3>(3 * j)) << s.joint(j).name;
  // With the whole body allowed, the spine helps reach: some joint outside the limb moves.
  options.chain_length = 0;
  const DragResult whole = dragger.drag(q0, hand, target, {}, options);
  bool outside_moved = false;
  for (int j = 0; j < s.joint_count(); ++j)
    if (std::find(chain.begin(), chain.end(), j) == chain.end())
      outside_moved = outside_moved || whole.pose.segment<3>(3 * j) != q0.segment<3>(3 * j);
  EXPECT_TRUE(outside_moved);
}

double min_clearance(const RepulsiveEnergy& energy, const VecX& q) {
  std::vector<double> c;
  energy.evaluate(q, &c);
  return *std::min_element(c.begin(), c.end());
}

// Held into the chest for many frames, the hand stops at the margin (it used to creep on until
// the limbs touched), and dragged back out it moves away at once instead of sticking there.
TEST(PoseDragger, PressedIntoTheChestItStopsAtTheMarginAndPullsBackOut) {
  const rig::Skeleton s = testing::make_humanoid();
  const rig::Body body = rig::build_body(s);
  const PoseDragger dragger(s, body);
  const RepulsiveEnergy energy(s, body);
  VecX q = rig::rest_pose(s);
  const int hand = s.find("LeftHand");
  const Vec3 start = rig::joint_positions(s, q)[hand];
  const Vec3 inside_chest = rig::joint_positions(s, q)[s.find("Chest")];
  const DragOptions options;
  ASSERT_GT(min_clearance(energy, q), options.margin);
  bool blocked = false;
  for (int frame = 0; frame < 300; ++frame) {
    const DragResult r = dragger.drag(q, hand, inside_chest, {}, options);
    blocked = blocked || r.blocked;
    q = r.pose;
    ASSERT_GE(min_clearance(energy, q), options.margin * (1.0 - 1e-6)) << "frame " << frame;
  }
  EXPECT_TRUE(blocked) << "the chest is in the way";
  const Vec3 pressed = rig::joint_positions(s, q)[hand];
  const DragResult back = dragger.drag(q, hand, start, {}, options);
  const Vec3 pulled = rig::joint_positions(s, back.pose)[hand];
  EXPECT_LT((pulled - start).norm(), (pressed - start).norm() - 0.01) << "one frame pulls the hand 1 cm back out";
}

}  // namespace
}  // namespace untangle::solver

#include "rig/body.h"

#include <gtest/gtest.h>

#include "support/test_rig.h"

namespace untangle::rig {
namespace {

TEST(Body, HumanoidHasTheBenchmarkPairCount) {
  // ../shared/bench/README.md: 177 pairs for this rig (21 segments, shared-joint and rest-overlap
  // pairs left out).
  const Body body = build_body(testing::make_humanoid());
  EXPECT_EQ(body.segments.size(), 21u);
  EXPECT_EQ(body.pairs.size(), 177u);
  EXPECT_GT(body.rest_overlap_pairs, 0);
}

TEST(Body, NoPairSharesAJointAndNoneOverlapsAtRest) {
  const Skeleton s = testing::make_humanoid();
  const Body body = build_body(s);
  JointFrames rest;
  forward_kinematics(s, rest_pose(s), rest);
  for (const SegmentPair& p : body.pairs) {
    const Segment& a = body.segments[p.a];
    const Segment& b = body.segments[p.b];
    EXPECT_NE(a.joint, b.joint);
    EXPECT_NE(a.joint, b.child);
    EXPECT_NE(a.child, b.joint);
    EXPECT_GT(pair_clearance(body, rest, p), 0.0);
  }
}

TEST(Body, TinyBonesAndBonesWithoutRadiusAreSkippedWithAReason) {
  std::vector<Joint> joints = testing::make_humanoid().joints();
  Joint finger;
  finger.name = "LeftFingerTip";
  finger.parent = static_cast<int>(joints.size()) - 1;  // below RightToeEnd: any leaf will do
  finger.offset = Vec3(0.01, 0, 0);
  finger.radius = 0.01;
  joints.push_back(finger);
  joints[1].radius = -1.0;  // Spine: no radius
  const Body body = build_body(Skeleton(joints, Eigen::Isometry3d::Identity()));
  EXPECT_EQ(body.segments.size(), 20u);
  ASSERT_EQ(body.skipped.size(), 2u);
  EXPECT_NE(body.skipped[0].reason.find("radius"), std::string::npos);
  EXPECT_NE(body.skipped[1].reason.find("2%"), std::string::npos);
}

}  // namespace
}  // namespace untangle::rig

namespace untangle::rig {
namespace {

// A Mixamo-like hand: five three-link fingers on the left hand, links long enough to keep their
// capsules. Finger-against-finger pairs are left out; fingers still repel the rest of the body.
TEST(Body, PairsInsideOneHandAreLeftOutButFingersStillMeetTheBody) {
  std::vector<Joint> joints = testing::make_humanoid().joints();
  const int hand = [&] {
    for (size_t j = 0; j < joints.size(); ++j)
      if (joints[j].name == "LeftHand") return static_cast<int>(j);
    return -1;
  }();
  for (int f = 0; f < 5; ++f) {
    int parent = hand;
    for (int link = 0; link < 3; ++link) {
      Joint j;
      j.name = "LeftFinger" + std::to_string(f) + "_" + std::to_string(link);
      j.parent = parent;
      j.offset = link == 0 ? Vec3(0.09, 0.0, 0.02 * (f - 2)) : Vec3(0.045, 0.0, 0.0);
      j.radius = 0.008;
      joints.push_back(j);
      parent = static_cast<int>(joints.size()) - 1;
    }
  }
  const Skeleton s(joints, Eigen::Isometry3d::Identity());
  const Body body = build_body(s);
  const Body plain = build_body(testing::make_humanoid());
  EXPECT_GT(body.extremity_pairs, 0);
  EXPECT_EQ(plain.extremity_pairs, 0);  // the benchmark's convention is untouched
  auto in_hand = [&](const Segment& seg) { return s.is_ancestor_or_self(hand, seg.joint); };
  int finger_body_pairs = 0;
  for (const SegmentPair& p : body.pairs) {
    const bool a = in_hand(body.segments[p.a]), b = in_hand(body.segments[p.b]);
    EXPECT_FALSE(a && b) << body.segments[p.a].name << " / " << body.segments[p.b].name;
    if (a != b) ++finger_body_pairs;
  }
  EXPECT_GT(finger_body_pairs, 50);
}

}  // namespace
}  // namespace untangle::rig

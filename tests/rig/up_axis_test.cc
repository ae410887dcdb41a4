// The up axis a skeleton stands along (rig/up_axis.h): the trunk's side of the pelvis, whichever
// world axis that is, and not fooled by a single-joint root above the pelvis.
#include "rig/up_axis.h"

#include <gtest/gtest.h>

#include "support/test_rig.h"

namespace untangle::rig {
namespace {

constexpr double kQuarterTurn = 1.57079632679489661923;

std::vector<Joint> joints_of(const Skeleton& skeleton) {
  std::vector<Joint> joints;
  for (int j = 0; j < skeleton.joint_count(); ++j) joints.push_back(skeleton.joint(j));
  return joints;
}

Skeleton turned(const Skeleton& skeleton, const Eigen::AngleAxisd& turn) {
  Eigen::Isometry3d frame = skeleton.root_frame();
  frame.prerotate(turn.toRotationMatrix());
  return Skeleton(joints_of(skeleton), frame);
}

TEST(UpAxis, AHumanoidStandsAlongWhicheverAxisItsRestPoseDoes) {
  const Skeleton y_up = testing::make_humanoid();
  EXPECT_EQ(up_axis(y_up), Vec3::UnitY());
  // A tool that writes z up: the same skeleton turned +90 degrees about x.
  EXPECT_EQ(up_axis(turned(y_up, Eigen::AngleAxisd(kQuarterTurn, Vec3::UnitX()))), Vec3::UnitZ());
  // Upside down is -y, lying on its side is +-x: the axis follows the trunk, not a convention.
  EXPECT_EQ(up_axis(turned(y_up, Eigen::AngleAxisd(2 * kQuarterTurn, Vec3::UnitX()))), -Vec3::UnitY());
  EXPECT_EQ(up_axis(turned(y_up, Eigen::AngleAxisd(kQuarterTurn, Vec3::UnitZ()))), -Vec3::UnitX());
}

TEST(UpAxis, ASingleChildRootAboveThePelvisIsLookedThrough) {
  const Skeleton humanoid = testing::make_humanoid();
  std::vector<Joint> joints = joints_of(humanoid);
  // An exporter's root bone at the floor, 1 m below the hips, with the hips its only child.
  Joint floor = joints.front();
  floor.name = "Root";
  floor.parent = -1;
  for (Joint& j : joints) ++j.parent;  // every parent index shifts by one; the hips' -1 becomes 0
  joints.front().offset = Vec3(0, 1, 0);
  floor.offset = Vec3::Zero();
  joints.insert(joints.begin(), floor);
  EXPECT_EQ(up_axis(Skeleton(joints, humanoid.root_frame())), Vec3::UnitY());
}

}  // namespace
}  // namespace untangle::rig

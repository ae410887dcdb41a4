#include "rig/forward_kinematics.h"

#include <gtest/gtest.h>

#include <random>

#include "rig/body.h"
#include "support/test_rig.h"

namespace untangle::rig {
namespace {

TEST(ForwardKinematics, RestPoseMatchesOffsets) {
  const Skeleton s = testing::make_humanoid();
  const std::vector<Vec3> p = joint_positions(s, rest_pose(s));
  EXPECT_LT((p[s.find("LeftHand")] - Vec3(0.19 + 0.28 + 0.26, 1.0 + 0.3 + 0.17, 0.0)).norm(), 1e-12);
  EXPECT_LT((p[s.find("RightToeEnd")] - Vec3(-0.1, 1.0 - 0.05 - 0.43 - 0.42 - 0.06, 0.16)).norm(), 1e-12);
}

TEST(ForwardKinematics, AxesAreTheDerivativesOfJointPositions) {
  const Skeleton s = testing::make_humanoid();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VecX q = rest_pose(s);
  for (int k = 3; k < q.size(); ++k) q[k] = u(rng);
  JointFrames f;
  forward_kinematics(s, q, f);
  const int hand = s.find("LeftHandEnd");
  const double h = 1e-6;
  for (int j : {s.find("Chest"), s.find("LeftArm"), s.find("LeftForeArm")}) {
    for (int a = 0; a < 3; ++a) {
      VecX qp = q, qm = q;
      qp[3 * j + a] += h;
      qm[3 * j + a] -= h;
      const Vec3 fd = (joint_positions(s, qp)[hand] - joint_positions(s, qm)[hand]) / (2 * h);
      const Vec3 analytic = f.axes[j].col(a).cross(f.position[hand] - f.position[j]);
      EXPECT_LT((fd - analytic).norm(), 1e-7) << s.joint(j).name << " axis " << a;
    }
  }
}

TEST(ForwardKinematics, MovingTheRootFrameMovesEverythingRigidly) {
  const Skeleton s = testing::make_humanoid();
  std::vector<Joint> joints = s.joints();
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.translate(Vec3(3, -1, 2));
  frame.rotate(Eigen::AngleAxisd(0.8, Vec3(0, 1, 1).normalized()));
  const Skeleton moved(joints, frame);
  std::mt19937 rng(5);
  const Body body = build_body(s);
  const VecX q = testing::random_clear_pose(s, body, rng);
  const std::vector<Vec3> a = joint_positions(s, q), b = joint_positions(moved, q);
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < a.size(); ++j) EXPECT_NEAR((a[i] - a[j]).norm(), (b[i] - b[j]).norm(), 1e-12);
  EXPECT_LT((b[0] - frame * a[0]).norm(), 1e-12);
}

TEST(ForwardKinematics, CoordinatesFromLocalRotationRoundTripAndPreferLimits) {
  const Skeleton s = testing::make_humanoid();
  const Joint& arm = s.joint(s.find("LeftArm"));
  const Vec3 e(0.4, -1.2, 0.9);
  const Quat local = local_rotation(arm, e);
  EXPECT_LT((coordinates_from_local_rotation(arm, local) - e).norm(), 1e-9);
  // A forearm bend of -140 deg about y lies inside [-150, 0]; its Euler twin (|y| <= 90) does not.
  const Joint& forearm = s.joint(s.find("LeftForeArm"));
  const Vec3 bend(0.0, -140.0 * kDegToRad, 0.0);
  EXPECT_LT((coordinates_from_local_rotation(forearm, local_rotation(forearm, bend)) - bend).norm(), 1e-9);
}

}  // namespace
}  // namespace untangle::rig

#include "rig/forward_kinematics.h"

#include <gtest/gtest.h>

#include <random>

#include "rig/body.h"
#include "rig/euler.h"
#include "support/test_rig.h"

namespace untangle::rig {
namespace {

Quat random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
}

// The humanoid with a random coordinate frame (Joint::axes) at every joint, and random rest
// rotations too, so that neither frame is special.
Skeleton humanoid_with_random_axes(std::mt19937& rng, bool free_of_limits) {
  std::vector<Joint> joints = testing::make_humanoid().joints();
  for (size_t j = 0; j < joints.size(); ++j) {
    joints[j].axes = random_rotation(rng);
    if (j > 0) {
      // Keep the world layout: turning joint j's rest frame must not move its children.
      const Quat turn = random_rotation(rng);
      joints[j].rest = joints[j].rest * turn;
      for (size_t c = j + 1; c < joints.size(); ++c)
        if (joints[c].parent == static_cast<int>(j)) joints[c].offset = turn.conjugate() * joints[c].offset;
    }
    if (free_of_limits) {
      joints[j].has_limits = false;
      joints[j].limits = {};
    }
  }
  return Skeleton(std::move(joints), Eigen::Isometry3d::Identity());
}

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

// A pose at a joint limit, stored as 32-bit floats, reads back a hair past it: it must stay the
// same coordinates, not flip to its Euler twin (a locked axis would read 180 degrees).
TEST(ForwardKinematics, APoseAtALimitReadBackFromFloatsKeepsItsCoordinates) {
  const Skeleton s = testing::make_humanoid();
  const Joint& arm = s.joint(s.find("LeftArm"));
  const double past_limit = 1e-7;  // what float rounding of a quaternion does to an angle
  const Vec3 e(0.3, arm.limits[1].lo - past_limit, 0.2);
  EXPECT_LT((coordinates_from_local_rotation(arm, local_rotation(arm, e)) - e).norm(), 1e-9);
}

TEST(ForwardKinematics, TurnedAxesAreTheDerivativesOfEveryDescendant) {
  std::mt19937 rng(11);
  const Skeleton s = humanoid_with_random_axes(rng, false);
  for (int j = 0; j < s.joint_count(); ++j) ASSERT_TRUE(s.has_turned_axes(j));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VecX q = rest_pose(s);
  for (int k = 3; k < q.size(); ++k) q[k] = u(rng);
  JointFrames f;
  forward_kinematics(s, q, f);
  const double h = 1e-6;
  int checked = 0;
  for (int j = 1; j < s.joint_count(); ++j) {
    for (int a = 0; a < 3; ++a) {
      VecX qp = q, qm = q;
      qp[3 * j + a] += h;
      qm[3 * j + a] -= h;
      const std::vector<Vec3> pp = joint_positions(s, qp), pm = joint_positions(s, qm);
      for (int d = j + 1; d < s.joint_count(); ++d) {
        if (!s.is_ancestor_or_self(j, d)) continue;
        const Vec3 fd = (pp[d] - pm[d]) / (2 * h);
        const Vec3 analytic = f.axes[j].col(a).cross(f.position[d] - f.position[j]);
        EXPECT_LT((fd - analytic).norm(), 1e-7) << s.joint(j).name << " axis " << a << " -> " << s.joint(d).name;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(ForwardKinematics, TurnedAxesGiveTheWorldRotationOfTheLocalRotations) {
  std::mt19937 rng(12);
  const Skeleton s = humanoid_with_random_axes(rng, false);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  VecX q = rest_pose(s);
  for (int k = 3; k < q.size(); ++k) q[k] = u(rng);
  JointFrames f;
  forward_kinematics(s, q, f);
  std::vector<Quat> world(s.joint_count());
  for (int j = 0; j < s.joint_count(); ++j) {
    const Quat local = local_rotation(s.joint(j), q.segment<3>(3 * j));
    world[j] = s.joint(j).parent < 0 ? local : world[s.joint(j).parent] * local;
    EXPECT_LT((f.rotation[j] - world[j].toRotationMatrix()).norm(), 1e-12) << s.joint(j).name;
  }
  // The joint's own rotation is turned about its axes: at rest, coordinate a turns about
  // rest · axes · e_a (parent frame), which is what the axes columns say in world space.
  forward_kinematics(s, rest_pose(s), f);
  for (int j = 1; j < s.joint_count(); ++j) {
    const Mat3 parent = f.rotation[s.joint(j).parent];
    const Mat3 expected = parent * (s.joint(j).rest * s.joint(j).axes).toRotationMatrix();
    EXPECT_LT((f.axes[j] - expected).norm(), 1e-12) << s.joint(j).name;
  }
}

TEST(ForwardKinematics, TurnedAxesRoundTripThroughLocalRotations) {
  std::mt19937 rng(13);
  const Skeleton s = humanoid_with_random_axes(rng, true);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), tilt(-1.5, 1.5);
  for (int trial = 0; trial < 200; ++trial) {
    const Joint& joint = s.joint(1 + trial % (s.joint_count() - 1));
    const Vec3 e(angle(rng), tilt(rng), angle(rng));  // |y| < 90 deg: the principal solution
    EXPECT_LT((coordinates_from_local_rotation(joint, local_rotation(joint, e)) - e).norm(), 1e-9) << joint.name;
  }
  // With limits and turned axes the solution inside the limits still wins over its twin.
  std::vector<Joint> joints = testing::make_humanoid().joints();
  Joint forearm = joints[testing::make_humanoid().find("LeftForeArm")];
  forearm.axes = random_rotation(rng);
  const Vec3 bend(0.0, -140.0 * kDegToRad, 0.0);
  EXPECT_LT((coordinates_from_local_rotation(forearm, local_rotation(forearm, bend)) - bend).norm(), 1e-9);
}


// Forward kinematics as it was before Joint::axes: the reference the identity case must match.
void forward_kinematics_without_axes(const Skeleton& skeleton, const VecX& q, JointFrames& out) {
  const int n = skeleton.joint_count();
  out.position.resize(n);
  out.rotation.resize(n);
  out.axes.resize(n);
  auto turn = [](Mat3& m, int a, int b, double angle) {
    if (angle == 0.0) return;
    const double c = std::cos(angle), s = std::sin(angle);
    const Vec3 ca = m.col(a), cb = m.col(b);
    m.col(a) = c * ca + s * cb;
    m.col(b) = c * cb - s * ca;
  };
  const Mat3 frame_rotation = skeleton.root_frame().linear();
  const Vec3 frame_origin = skeleton.root_frame().translation();
  for (int j = 0; j < n; ++j) {
    const Joint& joint = skeleton.joint(j);
    const Mat3 parent_rotation = joint.parent < 0 ? frame_rotation : out.rotation[joint.parent];
    out.position[j] = joint.parent < 0 ? Vec3(frame_origin + frame_rotation * joint.offset)
                                       : Vec3(out.position[joint.parent] + parent_rotation * joint.offset);
    Mat3 m = parent_rotation * joint.rest.toRotationMatrix();
    out.axes[j].col(2) = m.col(2);
    turn(m, 0, 1, q[3 * j + 2]);
    out.axes[j].col(1) = m.col(1);
    turn(m, 2, 0, q[3 * j + 1]);
    out.axes[j].col(0) = m.col(0);
    turn(m, 1, 2, q[3 * j]);
    out.rotation[j] = m;
  }
}

TEST(ForwardKinematics, IdentityAxesAreBitIdenticalToTheRestFrameConvention) {
  std::mt19937 rng(14);
  std::vector<Joint> joints = testing::make_humanoid().joints();
  for (size_t j = 1; j < joints.size(); ++j) joints[j].rest = random_rotation(rng);
  joints[3].axes = Quat(-1.0, 0.0, 0.0, 0.0);  // the identity with the other sign is the identity too
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.rotate(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
  const Skeleton s(joints, frame);
  for (int j = 0; j < s.joint_count(); ++j) ASSERT_FALSE(s.has_turned_axes(j));
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  VecX q = rest_pose(s);
  for (int k = 3; k < q.size(); ++k) q[k] = u(rng);
  JointFrames now, before;
  forward_kinematics(s, q, now);
  forward_kinematics_without_axes(s, q, before);
  for (int j = 0; j < s.joint_count(); ++j) {
    EXPECT_TRUE(now.position[j] == before.position[j]) << s.joint(j).name;
    EXPECT_TRUE(now.rotation[j] == before.rotation[j]) << s.joint(j).name;
    EXPECT_TRUE(now.axes[j] == before.axes[j]) << s.joint(j).name;
    const Joint& joint = s.joint(j);
    const Vec3 e = q.segment<3>(3 * j);
    const Quat local = local_rotation(joint, e);
    EXPECT_TRUE(local.coeffs() == (joint.rest * euler_to_quat(e)).normalized().coeffs()) << joint.name;
    const auto pair = matrix_to_euler_pair((joint.rest.conjugate() * local.normalized()).toRotationMatrix());
    const Vec3 back = coordinates_from_local_rotation(joint, local);
    EXPECT_TRUE(back == pair[0] || back == pair[1]) << joint.name;
  }
}

}  // namespace
}  // namespace untangle::rig

#pragma once
// Forward kinematics: world frames of every joint for a pose q, and the world axes about which
// each joint coordinate turns (what the analytic gradient and the IK Jacobian need).
#include <vector>

#include "core/types.h"
#include "rig/skeleton.h"

namespace untangle::rig {

struct JointFrames {
  std::vector<Vec3> position;  // #joints world origins
  std::vector<Mat3> rotation;  // #joints world rotations (after the joint's own rotation)
  std::vector<Mat3> axes;      // #joints; column a = world axis of coordinate a (x, y, z), Joint::axes included
};

// q  #coordinates joint coordinates (skeleton.h). Reuses out's storage.
void forward_kinematics(const Skeleton& skeleton, const VecX& q, JointFrames& out);
// Only the joints marked in `needed` (#joints), which must hold every needed joint's ancestors too
// (a joint is placed from its parent's frame); the others keep what they held. For checks that
// need a few pairs' clearances, where placing the whole skeleton costs more than the pairs.
void forward_kinematics_of(const Skeleton& skeleton, const VecX& q, const std::vector<char>& needed, JointFrames& out);
// World frames from each joint's local rotation (#joints, rest and axes included, as local_rotation
// gives it) instead of its coordinates: what a glTF player does with a key's quaternions, without a
// round trip through Euler angles. Fills position and rotation only (axes are the gradient's);
// `needed` as for forward_kinematics_of, or null for every joint.
void frames_from_rotations(const Skeleton& skeleton, const std::vector<Quat>& local, const std::vector<char>* needed,
                           JointFrames& out);

// Local rotation of joint j at coordinates e = (x, y, z): rest · axes · Rz · Ry · Rx · axes⁻¹.
Quat local_rotation(const Joint& joint, const Vec3& e);

// Files store rotations as 32-bit floats: a pose written at a joint limit reads back up to this
// far past it (radians, summed over the joint's axes), and must not flip to its Euler twin for that.
constexpr double kFloatAngle = 1e-5;
// How far coordinates e lie outside the joint's limits (radians, summed over its axes; 0 inside).
double limit_violation(const Joint& joint, const Vec3& e);
// Inside up to kFloatAngle: the one reading of "inside" by which a rotation's Euler triple is chosen
// (here and wherever keys are read into coordinates).
inline bool inside_limits(const Joint& joint, const Vec3& e) { return limit_violation(joint, e) <= kFloatAngle; }

// Coordinates of joint j for a local rotation: of the two Euler solutions the one with |y| <= 90°,
// unless only the other lies inside the joint's limits.
Vec3 coordinates_from_local_rotation(const Joint& joint, const Quat& local);

// World position of every joint; convenience for tests and tools.
std::vector<Vec3> joint_positions(const Skeleton& skeleton, const VecX& q);

}  // namespace untangle::rig

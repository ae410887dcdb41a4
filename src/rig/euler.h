#pragma once
// Joint coordinates: each joint's local rotation is rest · axes · Rz(z) · Ry(y) · Rx(x) · axes⁻¹
// (Joint::axes, identity unless set, is the convention of the benchmark files' `extras.limits_deg`).
// Keeping the angles as coordinates makes joint limits linear (box) constraints, as the paper's
// eq. 3 wants.
#include <array>

#include "core/types.h"

namespace untangle::rig {

// R = Rz(e.z) · Ry(e.y) · Rx(e.x); e = (x, y, z) in radians.
Mat3 euler_to_matrix(const Vec3& e);
Quat euler_to_quat(const Vec3& e);

// Both Euler triples that give R: (x, y, z) with |y| <= pi/2 first, and its twin
// (x + pi, pi - y, z + pi), each wrapped to (-pi, pi].
std::array<Vec3, 2> matrix_to_euler_pair(const Mat3& R);
// The first of the pair alone, and the twin of a triple (the same rotation, y mirrored about 90°).
Vec3 matrix_to_euler(const Mat3& R);
Vec3 euler_twin(const Vec3& e);

// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

// Rotation angle (radians, in [0, pi]) of the rotation taking a to b.
double rotation_angle_between(const Quat& a, const Quat& b);

// A rotation as its axis times its angle (radians, the short way round), and back.
Vec3 rotation_vector(const Quat& q);
Quat rotation_of_vector(const Vec3& v);

}  // namespace untangle::rig

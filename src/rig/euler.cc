#include "rig/euler.h"

#include <algorithm>
#include <cmath>

namespace untangle::rig {

Mat3 euler_to_matrix(const Vec3& e) {
  const double cx = std::cos(e.x()), sx = std::sin(e.x());
  const double cy = std::cos(e.y()), sy = std::sin(e.y());
  const double cz = std::cos(e.z()), sz = std::sin(e.z());
  Mat3 R;
  R << cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx,  //
      sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx,   //
      -sy, cy * sx, cy * cx;
  return R;
}

namespace {
// The turn by `angle` about a coordinate axis, as Eigen builds it from an AngleAxis (cos and sin of
// the half angle), without the two calls for a 0 angle: most joints keep some axis at 0 (a locked
// one always; 38% of a bench path's coordinates), and cos(+-0) = 1 and sin(+-0) = +-0 exactly, so
// the bits are the same.
Quat axis_turn(double angle, const Vec3& axis) {
  if (angle != 0.0) return Quat(Eigen::AngleAxisd(angle, axis));
  const double half = 0.5 * angle;  // +-0, the sine of itself
  return Quat(1.0, half * axis.x(), half * axis.y(), half * axis.z());
}
}  // namespace

Quat euler_to_quat(const Vec3& e) {
  const Quat qx = axis_turn(e.x(), Vec3::UnitX());
  const Quat qy = axis_turn(e.y(), Vec3::UnitY());
  const Quat qz = axis_turn(e.z(), Vec3::UnitZ());
  return (qz * qy * qx).normalized();
}

double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

Vec3 matrix_to_euler(const Mat3& R) {
  // From R(2,0) = -sin y, R(2,1) = cos y sin x, R(2,2) = cos y cos x, R(1,0) = sin z cos y, R(0,0) = cos z cos y.
  const double sy = std::clamp(-R(2, 0), -1.0, 1.0);
  const double cy = std::sqrt(std::max(0.0, 1.0 - sy * sy));
  Vec3 e;
  if (cy > 1e-9) {
    e = Vec3(std::atan2(R(2, 1), R(2, 2)), std::atan2(sy, cy), std::atan2(R(1, 0), R(0, 0)));
  } else {
    // Gimbal lock: only x - z (or x + z) is defined; put it all on x.
    const double y = sy > 0 ? kPi / 2 : -kPi / 2;
    const double x = sy > 0 ? std::atan2(R(0, 1), R(1, 1)) : std::atan2(-R(0, 1), R(1, 1));
    e = Vec3(x, y, 0.0);
  }
  return e;
}

Vec3 euler_twin(const Vec3& e) {
  return Vec3(wrap_angle(e.x() + kPi), wrap_angle(kPi - e.y()), wrap_angle(e.z() + kPi));
}

std::array<Vec3, 2> matrix_to_euler_pair(const Mat3& R) {
  const Vec3 e = matrix_to_euler(R);
  return {e, euler_twin(e)};
}

Vec3 rotation_vector(const Quat& q) {
  const Quat short_way = q.w() < 0.0 ? Quat(-q.coeffs()) : q;
  const Eigen::AngleAxisd turn(short_way.normalized());
  return turn.angle() * turn.axis();
}

Quat rotation_of_vector(const Vec3& v) {
  const double angle = v.norm();
  return angle > 0.0 ? Quat(Eigen::AngleAxisd(angle, v / angle)) : Quat::Identity();
}

double rotation_angle_between(const Quat& a, const Quat& b) {
  const double d = std::min(1.0, std::abs(a.coeffs().dot(b.coeffs()) /
                                          (a.coeffs().norm() * b.coeffs().norm())));
  return 2.0 * std::acos(d);
}

}  // namespace untangle::rig

#include "rig/euler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace untangle::rig {
namespace {

TEST(Euler, MatrixAndQuaternionAgreeWithZYXProduct) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int i = 0; i < 200; ++i) {
    const Vec3 e(angle(rng), angle(rng), angle(rng));
    const Mat3 expected = (Eigen::AngleAxisd(e.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(e.y(), Vec3::UnitY()) *
                           Eigen::AngleAxisd(e.x(), Vec3::UnitX()))
                              .toRotationMatrix();
    EXPECT_LT((euler_to_matrix(e) - expected).norm(), 1e-12);
    EXPECT_LT((euler_to_quat(e).toRotationMatrix() - expected).norm(), 1e-12);
  }
}

// Every pose's quaternions come from euler_to_quat, which skips the trigonometry of 0 angles: the
// bits must be those of the three AngleAxis turns, +0 and -0 angles included (a sign of zero can
// decide an atan2 later), or paths would change with the shortcut.
TEST(Euler, QuaternionOfZeroAnglesIsBitForBitTheAxisTurnsProduct) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_int_distribution<int> kind(0, 2);
  for (int i = 0; i < 3000; ++i) {
    Vec3 e;
    for (int c = 0; c < 3; ++c) e[c] = kind(rng) == 0 ? angle(rng) : (kind(rng) == 0 ? -0.0 : 0.0);
    const Quat expected = (Quat(Eigen::AngleAxisd(e.z(), Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(e.y(), Vec3::UnitY())) *
                           Quat(Eigen::AngleAxisd(e.x(), Vec3::UnitX())))
                              .normalized();
    const Quat q = euler_to_quat(e);
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(q.coeffs()[c], expected.coeffs()[c]) << "triple " << e.transpose() << ", component " << c;
      EXPECT_EQ(std::signbit(q.coeffs()[c]), std::signbit(expected.coeffs()[c])) << "triple " << e.transpose();
    }
  }
}

TEST(Euler, BothDecompositionsRebuildTheRotation) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int i = 0; i < 500; ++i) {
    const Vec3 e(angle(rng), 0.5 * angle(rng), angle(rng));
    const Mat3 R = euler_to_matrix(e);
    const auto pair = matrix_to_euler_pair(R);
    EXPECT_LE(std::abs(pair[0].y()), kPi / 2 + 1e-12);
    EXPECT_LT((euler_to_matrix(pair[0]) - R).norm(), 1e-9) << i;
    EXPECT_LT((euler_to_matrix(pair[1]) - R).norm(), 1e-9) << i;
  }
}

TEST(Euler, GimbalLockStillRebuildsTheRotation) {
  for (double y : {kPi / 2, -kPi / 2}) {
    const Mat3 R = euler_to_matrix(Vec3(0.3, y, -0.2));
    EXPECT_LT((euler_to_matrix(matrix_to_euler_pair(R)[0]) - R).norm(), 1e-9);
  }
}

TEST(Euler, WrapAngleStaysInHalfOpenRange) {
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(3 * kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(0.25), 0.25, 1e-15);
}

TEST(Euler, RotationAngleBetweenIsTheGeodesicDistance) {
  const Quat a(Eigen::AngleAxisd(0.2, Vec3::UnitX()));
  const Quat b = a * Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  EXPECT_NEAR(rotation_angle_between(a, b), 0.7, 1e-12);
  // q and -q are the same rotation.
  EXPECT_NEAR(rotation_angle_between(a, Quat(-b.coeffs())), 0.7, 1e-12);
}

}  // namespace
}  // namespace untangle::rig

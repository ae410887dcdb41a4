#pragma once
// Eigen aliases shared by every module. Double precision throughout: clearances of a few
// millimetres on a 2 m body must survive thousands of solver steps.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace untangle {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;
using Quat = Eigen::Quaterniond;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;

}  // namespace untangle

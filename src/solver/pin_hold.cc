#include "solver/pin_hold.h"

#include <algorithm>

#include "solver/constraints.h"

namespace untangle::solver {

namespace {

// Keeps the normal equations solvable when pins pull against each other.
constexpr double kPinDamping = 1e-8;
// A correction longer than this (radians, joint-coordinate norm) is not a small fix of a nearby
// pose but a jump across the pins' solution set (near-singular rows): the pose is left uncorrected,
// and the caller's pin check refuses it.
constexpr double kMaxPinCorrection = 0.1;

}  // namespace

double worst_pin_drift(const rig::Skeleton& skeleton, const VecX& q, const std::vector<rig::Pin>& pins,
                       rig::JointFrames& frames) {
  if (pins.empty()) return 0.0;
  rig::forward_kinematics(skeleton, q, frames);
  double worst = 0.0;
  for (const rig::Pin& pin : pins) worst = std::max(worst, (frames.position[pin.joint] - pin.target).norm());
  return worst;
}

VecX hold_pins(const rig::Skeleton& skeleton, const VecX& q, const std::vector<rig::Pin>& pins, int iterations) {
  if (pins.empty()) return q;
  const int n = skeleton.coordinate_count();
  const Eigen::Index rows = 3 * static_cast<Eigen::Index>(pins.size());
  VecX out = q;
  rig::JointFrames frames;
  for (int it = 0; it < iterations; ++it) {
    rig::forward_kinematics(skeleton, out, frames);
    MatX J(rows, n);
    VecX residual(rows);
    for (size_t i = 0; i < pins.size(); ++i) {
      J.middleRows(3 * i, 3) = position_jacobian(skeleton, frames, pins[i].joint);
      residual.segment<3>(3 * i) = pins[i].target - frames.position[pins[i].joint];
    }
    for (int k = 0; k < n; ++k)
      if (!skeleton.is_free(k)) J.col(k).setZero();
    MatX normal = J * J.transpose();
    normal.diagonal().array() += kPinDamping;
    const VecX correction = J.transpose() * normal.ldlt().solve(residual);
    if (correction.norm() > kMaxPinCorrection) return rig::clamp_to_limits(skeleton, q);
    out += correction;
  }
  return rig::clamp_to_limits(skeleton, out);
}

}  // namespace untangle::solver

#include "solver/pose_drag.h"

#include <algorithm>
#include <cmath>

namespace untangle::solver {
namespace {

// The clearances a certified step may use: all but `margin` of each pair's (none, inside it).
std::vector<double> beyond_margin(const std::vector<double>& clearances, double margin) {
  std::vector<double> usable(clearances);
  for (double& c : usable) c = std::max(c - margin, 0.0);
  return usable;
}

}  // namespace

bool PoseDragger::whole_step_keeps_clear(const VecX& q, const VecX& step, const std::vector<double>& before,
                                         double margin) const {
  std::vector<double> after;
  if (!std::isfinite(energy_.evaluate(q + step, &after).energy)) return false;
  for (int p = 0; p < bound_.pair_count(); ++p)
    if (after[p] < margin && after[p] < before[p]) return false;  // ends closer, inside the margin
  return ends_certify(bound_, turn_of_step(skeleton_, step), before, after);
}

std::vector<int> drag_chain(const rig::Skeleton& skeleton, int joint, int chain_length) {
  std::vector<int> chain;
  for (int a = skeleton.joint(joint).parent; a > 0; a = skeleton.joint(a).parent) {
    chain.push_back(a);
    if (chain_length > 0 && static_cast<int>(chain.size()) >= chain_length) break;
    if (chain_length == DragOptions::kLimbChain && skeleton.children(skeleton.joint(a).parent).size() > 1) break;
  }
  return chain;
}

PoseDragger::PoseDragger(const rig::Skeleton& skeleton, const rig::Body& body)
    : skeleton_(skeleton), body_(body), energy_(skeleton, body), bound_(skeleton, body) {}

DragResult PoseDragger::drag(const VecX& q0, int joint, const Vec3& target, const std::vector<Pin>& pins,
                             const DragOptions& options) const {
  DragResult out;
  out.pose = q0;
  if (joint <= 0 || joint >= skeleton_.joint_count()) return out;  // the root never moves
  std::vector<Pin> rows = pins;
  // A pin on the dragged joint itself would fight the drag: the drag wins while it lasts.
  for (std::size_t i = 0; i < rows.size();) rows[i].joint == joint ? (void)rows.erase(rows.begin() + i) : (void)++i;
  rows.push_back({joint, target});
  ProjectionOptions projection;
  projection.alpha = 0.5;  // half the remaining distance per iteration: smooth, and converges in a frame
  projection.movable.assign(skeleton_.coordinate_count(), false);
  for (const int a : drag_chain(skeleton_, joint, options.chain_length))
    for (int c = 0; c < 3; ++c) projection.movable[3 * a + c] = true;

  std::vector<double> clearances;
  VecX gradient;
  rig::JointFrames frames;
  VecX& q = out.pose;
  for (int it = 0; it < options.iterations; ++it) {
    VecX seed = VecX::Zero(q.size());
    EnergySample sample;
    if (options.collision_aware) {
      sample = energy_.evaluate_with_gradient(q, gradient, &clearances);
      if (!std::isfinite(sample.energy)) break;  // already touching: certified steps are impossible
      // The projection keeps the target and pin rows; in their null space this seed walks down the
      // energy, which is what makes limbs slide past each other. Only the chain slides: the rest of
      // the body holds still.
      for (int k = 0; k < seed.size(); ++k)
        if (!projection.movable[k]) gradient[k] = 0.0;
      const double g = gradient.norm();
      if (g > 0.0) seed = -options.slide * gradient / g;
    }
    rig::forward_kinematics(skeleton_, q, frames);
    VecX step = project_step(skeleton_, frames, q, seed, rows, nullptr, projection).step;
    const double norm = step.norm();
    if (norm < 1e-9) break;
    if (norm > options.max_step) step *= options.max_step / norm;
    step *= limit_fraction(skeleton_, q, step);
    if (options.collision_aware) {
      double s = certified_fraction(bound_, skeleton_, beyond_margin(clearances, options.margin), step,
                                    options.keep);
      // Pressed against a limb the certified fraction is about nothing, whichever way the step
      // goes: the whole step still counts when its two ends show it leaves the margin alone
      // (pulling away, or sliding along).
      if (s < 1.0 && whole_step_keeps_clear(q, step, clearances, options.margin)) s = 1.0;
      if (s < 1.0) out.blocked = true;
      step *= s;
    }
    q += step;
  }
  rig::forward_kinematics(skeleton_, q, frames);
  out.distance = (frames.position[joint] - target).norm();
  return out;
}

DragResult PoseDragger::turn(const VecX& q0, int k, double radians, const DragOptions& options) const {
  DragResult out;
  out.pose = q0;
  if (k < 0 || k >= skeleton_.coordinate_count() || !skeleton_.is_free(k)) return out;
  VecX& q = out.pose;
  // The limits first: what is left is the turn the collisions may cut short.
  double left = std::clamp(q[k] + radians, skeleton_.lower(k), skeleton_.upper(k)) - q[k];
  std::vector<double> clearances;
  for (int it = 0; it < 4 * options.iterations && std::abs(left) > 1e-12; ++it) {
    const double piece = std::clamp(left, -options.max_step, options.max_step);
    VecX step = VecX::Zero(q.size());
    step[k] = piece;
    if (options.collision_aware) {
      const EnergySample sample = energy_.evaluate(q, &clearances);
      if (!std::isfinite(sample.energy)) {  // already touching: no certified step exists
        out.blocked = true;
        break;
      }
      double s = certified_fraction(bound_, skeleton_, beyond_margin(clearances, options.margin), step,
                                    options.keep);
      if (s < 1.0 && whole_step_keeps_clear(q, step, clearances, options.margin)) s = 1.0;
      if (s < 1.0) out.blocked = true;
      step *= s;
      if (std::abs(step[k]) < 1e-9) break;  // pressed against a limb: the next frame tries again
    }
    q[k] += step[k];
    left -= step[k];
  }
  return out;
}

}  // namespace untangle::solver

#include "solver/constraints.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace untangle::solver {

namespace {

// Radians within which a coordinate counts as at its limit.
constexpr double kAtBound = 1e-9;
bool at_lower_bound(const rig::Skeleton& skeleton, const VecX& q, int k) {
  return q[k] <= skeleton.lower(k) + kAtBound;
}
bool at_upper_bound(const rig::Skeleton& skeleton, const VecX& q, int k) {
  return q[k] >= skeleton.upper(k) - kAtBound;
}

// True when coordinate k sits at (or beyond) a limit and `direction` pushes it further out.
bool pushes_past_limit(const rig::Skeleton& skeleton, const VecX& q, int k, double direction) {
  return (direction < 0.0 && at_lower_bound(skeleton, q, k)) || (direction > 0.0 && at_upper_bound(skeleton, q, k));
}

// Minimum-norm change of x (restricted to `active` columns) so that A x = b: x - A^T (A A^T)^+ (A x - b).
// Returns false when A A^T is singular (rank-deficient constraints).
bool project_affine(const MatX& A, const VecX& b, VecX& x, bool require_full_rank) {
  if (A.rows() == 0) return true;
  const MatX AAt = A * A.transpose();
  Eigen::CompleteOrthogonalDecomposition<MatX> cod(AAt);
  cod.setThreshold(1e-10);
  if (require_full_rank && cod.rank() < A.rows()) return false;
  const VecX l = cod.solve(A * x - b);
  x -= A.transpose() * l;
  return true;
}

}  // namespace

MatX position_jacobian(const rig::Skeleton& skeleton, const rig::JointFrames& frames, int joint) {
  MatX J = MatX::Zero(3, skeleton.coordinate_count());
  // A joint's origin moves with the rotations of its strict ancestors.
  for (int k = skeleton.joint(joint).parent; k >= 0; k = skeleton.joint(k).parent) {
    const Vec3 lever = frames.position[joint] - frames.position[k];
    for (int a = 0; a < 3; ++a) J.col(3 * k + a) = frames.axes[k].col(a).cross(lever);
  }
  return J;
}

Projection project_step(const rig::Skeleton& skeleton, const rig::JointFrames& frames, const VecX& q,
                        const VecX& step, const std::vector<Pin>& pins, const VecX* gradient,
                        const ProjectionOptions& options) {
  const int n = skeleton.coordinate_count();
  // Pin rows and their right-hand sides (K step = -alpha * drift), over all coordinates.
  MatX K(3 * pins.size(), n);
  VecX c(3 * pins.size());
  for (size_t i = 0; i < pins.size(); ++i) {
    K.middleRows(3 * i, 3) = position_jacobian(skeleton, frames, pins[i].joint);
    c.segment<3>(3 * i) = -options.alpha * (frames.position[pins[i].joint] - pins[i].target);
  }
  // Chars, set in plain loops without a branch: a vector<bool> set bit by bit behind `||` was most
  // of this function's time. `held_list` names the same coordinates, so that zeroing them walks the
  // few held instead of all.
  std::vector<char> held(n);
  for (int k = 0; k < n; ++k) held[k] = !skeleton.is_free(k);
  if (!options.movable.empty())
    for (int k = 0; k < n; ++k) held[k] |= !options.movable[k];
  std::vector<int> held_list;
  held_list.reserve(n);
  for (int k = 0; k < n; ++k)
    if (held[k]) held_list.push_back(k);
  // Only a coordinate at a bound can be pushed past it, and steps stop at the limits
  // (limit_fraction), so few are: the active set's rounds look at those alone.
  std::vector<int> at_bound;
  at_bound.reserve(n);
  for (int k = 0; k < n; ++k)
    if (!held[k] && (at_lower_bound(skeleton, q, k) || at_upper_bound(skeleton, q, k))) at_bound.push_back(k);

  Projection out;
  // Active set: holds every coordinate the step x pushes past a limit; true if any was added.
  auto hold_new_limits = [&](const VecX& x) {
    bool changed = false;
    for (int k : at_bound) {
      if (!held[k] && pushes_past_limit(skeleton, q, k, x[k])) {
        held[k] = true;
        held_list.push_back(k);
        changed = true;
        ++out.active_limits;
      }
    }
    return changed;
  };
  auto zero_held = [&](VecX& x) {
    for (int k : held_list) x[k] = 0.0;
  };
  // Without pins the projection is one row at most: closed form, no matrices (the interpolation's
  // hot path).
  VecX g;  // the unpinned energy row, reused across rounds
  auto solve_unpinned = [&](const VecX& start, bool with_energy_row) {
    VecX x = start;
    for (int round = 0; round < 8; ++round) {
      zero_held(x);
      if (with_energy_row) {
        g = *gradient;
        zero_held(g);
        const double gg = g.squaredNorm();
        if (gg < 1e-20) {
          out.energy_row_singular = true;
          return VecX(VecX::Zero(n));
        }
        const double target = options.sigma * std::sqrt(gg) * x.norm();
        x -= g * ((g.dot(x) - target) / gg);
      }
      if (!hold_new_limits(x)) break;
      x = start;
    }
    zero_held(x);
    return x;
  };
  auto solve = [&](const VecX& start, bool with_energy_row) {
    if (pins.empty()) return solve_unpinned(start, with_energy_row);
    // Active set: hold every coordinate that the projected step pushes past a limit, then redo.
    VecX x = start;
    for (int round = 0; round < 8; ++round) {
      std::vector<int> cols;
      for (int k = 0; k < n; ++k)
        if (!held[k]) cols.push_back(k);
      const int m = static_cast<int>(cols.size());
      VecX xr(m);
      for (int i = 0; i < m; ++i) xr[i] = x[cols[i]];
      const int rows = static_cast<int>(K.rows()) + (with_energy_row ? 1 : 0);
      MatX A(rows, m);
      VecX b(rows);
      for (int i = 0; i < m; ++i) A.block(0, i, K.rows(), 1) = K.col(cols[i]);
      b.head(K.rows()) = c;
      if (with_energy_row) {
        VecX gr(m);
        for (int i = 0; i < m; ++i) gr[i] = (*gradient)[cols[i]];
        A.row(rows - 1) = gr.transpose();
        b[rows - 1] = options.sigma * gr.norm() * xr.norm();
        if (!project_affine(A, b, xr, true)) {
          out.energy_row_singular = true;
          return VecX(VecX::Zero(n));
        }
      } else {
        project_affine(A, b, xr, false);
      }
      x.setZero(n);
      for (int i = 0; i < m; ++i) x[cols[i]] = xr[i];
      if (!hold_new_limits(x)) break;
    }
    return x;
  };

  out.step = solve(step, false);
  if (gradient && out.step.dot(*gradient) > 0.0) {
    out.used_energy_row = true;
    out.step = solve(out.step, true);
  }
  return out;
}

double limit_fraction(const rig::Skeleton& skeleton, const VecX& q, const VecX& step) {
  double s = 1.0;
  for (int k = 0; k < skeleton.coordinate_count(); ++k) {
    if (!skeleton.is_free(k) || step[k] == 0.0) continue;
    const double room = step[k] > 0.0 ? skeleton.upper(k) - q[k] : skeleton.lower(k) - q[k];
    s = std::min(s, std::max(0.0, room / step[k]));
  }
  return s;
}

}  // namespace untangle::solver

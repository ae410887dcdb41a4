#pragma once
// Linear constraints on a step (eq. 3-8): positional pins on joints, joint limits imposed only when
// a coordinate sits at a bound and the step would push it further out, and (eq. 6-8) a row that
// keeps the step from raising the energy.
#include <vector>

#include "core/types.h"
#include "rig/pin.h"
#include "rig/forward_kinematics.h"
#include "rig/skeleton.h"

namespace untangle::solver {

// Keep joint `joint`'s world origin at `target`.
using Pin = rig::Pin;

struct ProjectionOptions {
  // eq. 5: fraction of a pin's drift corrected per step. The paper's 0.01 let a pinned foot drift
  // 12 mm over one unfold of the test pose; 0.2 holds it within 1 mm.
  double alpha = 0.2;
  double sigma = -0.01;  // eq. 8: cosine with the gradient the re-projected step keeps (< 0: descent)
  // #coordinates: which may move (empty: every free coordinate). The drag IK moves one limb only.
  std::vector<bool> movable;
};

struct Projection {
  VecX step;                    // #coordinates projected step
  int active_limits = 0;        // coordinates held at a limit
  bool used_energy_row = false;  // eq. 6 was applied
  bool energy_row_singular = false;  // eq. 7's D D^T was not invertible
};

// Projects `step` (#coordinates, in radians) at pose q onto the null space of the active
// constraints: coordinates that never move, limits being pushed past, and pins (K step = -alpha * drift).
// When `gradient` is given and the projected step would raise the energy, re-projects with the
// gradient row appended (eq. 6-8) so that gradient . step = sigma |gradient| |step|.
Projection project_step(const rig::Skeleton& skeleton, const rig::JointFrames& frames, const VecX& q,
                        const VecX& step, const std::vector<Pin>& pins, const VecX* gradient,
                        const ProjectionOptions& options = {});

// Largest s in [0, 1] such that q + s * step stays inside the limits of every coordinate the step
// pushes outward (a coordinate already outside may not go further). Scaling the whole step, rather
// than clipping coordinates one by one, keeps the pin rows satisfied.
double limit_fraction(const rig::Skeleton& skeleton, const VecX& q, const VecX& step);

// The 3 x #coordinates Jacobian of joint `joint`'s world origin.
MatX position_jacobian(const rig::Skeleton& skeleton, const rig::JointFrames& frames, int joint);

}  // namespace untangle::solver

#pragma once
// Separation: from a pose whose limbs already touch or pass through each other, the smallest joint
// change that brings every pair to a target clearance. The energy and the certified steps need a
// clear start (G is infinite at contact); separation is what gets a penetrating pose there, so that
// repairing a clip, or a pose a user pushed through, can hand over to the usual machinery.
//
// Each iteration linearises the clearance of every pair closer than target + watch,
//   D_p(q + dq) ≈ D_p(q) + grad D_p . dq,
// asks penetrating or too-close pairs to rise to the target and holds the other watched pairs where
// they are (so one fix does not push another limb in), adds the pins as rows that keep their joints
// in place, and takes the least-norm dq of that linear system over the coordinates that may move
// (damped least squares; coordinates a step would push past a limit are held, active set). The step
// is capped in length and accepted only when the total shortfall sum_p max(0, target - D_p) plus the
// pins' drift falls (with no shortfall, an iteration only brings the pins back):
// separation moves through contact on purpose, so it is not certified; what it returns is checked.
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"
#include "rig/pin.h"
#include "rig/skeleton.h"

namespace untangle::solver {

struct SeparationOptions {
  double target = 0.002;  // metres: the clearance every pair must reach
  double watch = 0.01;    // metres above the target within which a clear pair is held in place
  int max_iterations = 200;
  double max_step = 0.1;   // radians (joint-coordinate norm) per iteration
  double damping = 1e-6;   // added to the normal equations' diagonal: rank-deficient rows stay solvable
  std::vector<rig::Pin> pins;
  std::vector<bool> movable;  // #coordinates: which may move (empty: every free coordinate)
};

struct SeparationResult {
  VecX pose;                   // #coordinates
  bool separated = false;      // every pair at or above the target
  double min_clearance = 0.0;  // metres, of the returned pose
  int worst_pair = -1;         // index into Body::pairs of the closest pair left
  double pin_drift = 0.0;      // metres, summed over the pins: how far they ended from their targets
  int iterations = 0;
};

// Per-pair clearance D_p and its gradient over q: row i of `rows` (#pairs given x #coordinates) is
// dD/dq of pairs[i] at the frames' pose. Points of a segment move with its joint, so coordinate k of
// an ancestor joint j moves them by w_k x (p - o_j); above the pair's common ancestor the two sides
// cancel. Where the two axes meet (no separation direction) their common normal is used.
void clearance_gradients(const rig::Skeleton& skeleton, const rig::Body& body, const rig::JointFrames& frames,
                         const std::vector<int>& pairs, VecX& clearance, MatX& rows);

// start  #coordinates. A start that already has every pair at the target is returned unchanged.
SeparationResult separate(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& start,
                          const SeparationOptions& options = {});

}  // namespace untangle::solver

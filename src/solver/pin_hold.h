#pragma once
// Pins along a motion that is being reshaped (smoothing): how far a pose lets its pins drift, and
// the least-norm joint change that brings them back. The solver's own steps hold pins as
// constraint rows (constraints.h); a smoothed pose is not such a step, so it is corrected instead.
#include <vector>

#include "core/types.h"
#include "rig/forward_kinematics.h"
#include "rig/pin.h"
#include "rig/skeleton.h"

namespace untangle::solver {

// Largest distance (metres) of a pinned joint from its target at q; `frames` is scratch.
double worst_pin_drift(const rig::Skeleton& skeleton, const VecX& q, const std::vector<rig::Pin>& pins,
                       rig::JointFrames& frames);

// q moved by Gauss-Newton iterations of the least-norm change over free coordinates that puts
// every pinned joint back on its target, then clamped into the joint limits. A correction that
// would jump further than a small fix leaves q as it was (clamped): the pins then stay off.
VecX hold_pins(const rig::Skeleton& skeleton, const VecX& q, const std::vector<rig::Pin>& pins, int iterations = 2);

}  // namespace untangle::solver

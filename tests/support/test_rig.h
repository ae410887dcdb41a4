#pragma once
// Skeletons for tests that must not depend on file loading: a small humanoid with the benchmark's
// proportions and limits, and random intersection-free poses of it.
#include <random>

#include "core/types.h"
#include "rig/body.h"
#include "rig/skeleton.h"

namespace untangle::testing {

// 22 joints, Hips root, radii and limits like ../shared/bench/rig.glb.
rig::Skeleton make_humanoid();

// A pose drawn uniformly within the joint limits that keeps every pair at least `min_clearance`
// apart (rejection sampling with a fixed seed).
VecX random_clear_pose(const rig::Skeleton& skeleton, const rig::Body& body, std::mt19937& rng,
                       double min_clearance = 0.005, double spread = 1.0);

}  // namespace untangle::testing

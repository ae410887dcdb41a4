#pragma once
// untangle-bench's scaling table: microseconds per energy + gradient as the pair count grows
// (exact, and with RepulsiveEnergy's broad phase), per-step cost of the walks, and unfold /
// interpolate times on a 65-joint character with fingers.
#include <utility>
#include <vector>

#include "core/types.h"
#include "rig/skeleton.h"

namespace untangle::bench {

struct ScalingInput {
  const rig::Skeleton* skeleton = nullptr;  // the benchmark rig
  std::vector<VecX> unfold_poses;           // its tangled postures
  std::vector<std::pair<VecX, VecX>> pairs;  // its interpolation problems
};

void print_scaling_table(const ScalingInput& input);

}  // namespace untangle::bench

#pragma once
// How a motion reads: its length in joint space and its sharpest corner.
#include <limits>
#include <vector>

#include "core/types.h"
#include "rig/skeleton.h"

namespace untangle::solver {

struct PathMetrics {
  double length = 0.0;          // sum over steps of the L2 norm over joints of each joint's rotation angle (rad)
  double sharpest_corner = 0.0;  // largest angle between consecutive steps (degrees)
};

// path  #poses x #coordinates. Steps are compared as per-joint rotation vectors (local frames),
// so the figures do not depend on the Euler coordinates. The walk stops at the first corner sharper
// than `stop_above` (degrees), for callers that only ask whether there is one: the figures then cover
// the path up to that corner.
PathMetrics measure_path(const rig::Skeleton& skeleton, const std::vector<VecX>& path,
                         double stop_above = std::numeric_limits<double>::infinity());
// The same for poses given as each joint's local rotation (a rig::KeyedMotion's keys), which a
// caller that writes or checks the motion has made already.
PathMetrics measure_rotations(const std::vector<std::vector<Quat>>& poses);

}  // namespace untangle::solver

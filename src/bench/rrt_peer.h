#pragma once
// The peer planner of untangle-bench --peers: OMPL's RRT-Connect plus its path simplifier, on the
// same capsule model the solver works on. OMPL (and the Boost it brings) stays inside rrt_peer.cc:
// this header names none of it, so only that one translation unit pays for its headers.
//
// Joint space: the skeleton's free coordinates of q (skeleton.h), boxed by the joint limits. A
// state is valid when every pair is clear (min clearance > 0, solver::RepulsiveEnergy); a motion
// between two states is checked by OMPL at discrete states, `validity_resolution` apart, so it can
// still pass two limbs through each other between them (solver::MotionChecker tells).
#include <string>
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/skeleton.h"

namespace untangle::bench {

// What the benchmark programs take for RrtPeerOptions' seed and time limit: the largest seed OMPL's
// generators take (std::uint_fast32_t holds at least 32 bits), and a planner that needs an hour
// for one pair has failed it.
constexpr double kMinSeed = 1.0, kMaxSeed = 4294967295.0;
constexpr double kMinPlanSeconds = 0.001, kMaxPlanSeconds = 3600.0;

struct RrtPeerOptions {
  double time_limit = 5.0;             // seconds RRT-Connect may plan before the problem counts as failed
  double validity_resolution = 0.002;  // OMPL's motion check step, a fraction of the space's extent
  unsigned seed = 1;                   // planner and simplifier: the same seed plans the same path
  bool simplify = true;                // run PathSimplifier::simplifyMax on the path found
};

struct RrtPeerResult {
  bool solved = false;       // an exact path from a to b within the time limit
  std::string status;        // OMPL's planner status in its own words ("Exact solution", "Timeout", ...)
  std::vector<VecX> path;    // #states poses q (full length), a first and b last; empty unless solved
  int planned_states = 0;    // states of the path RRT-Connect returned, before simplifying
  double plan_ms = 0.0, simplify_ms = 0.0;
};

// a, b  #coordinates poses, both clear. Coordinates that are not free are blended from a to b along
// the path (solver::blend_fixed_coordinates), as the solver's paths are.
RrtPeerResult plan_rrt_connect(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& a, const VecX& b,
                               const RrtPeerOptions& options = {});

}  // namespace untangle::bench

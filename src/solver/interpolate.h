#pragma once
// Interpolation (section 4.1): two fronts start at poses A and B; each iteration moves the one
// with the higher energy toward the other, projected onto the constraints (eq. 4) and, when that
// would raise its energy, re-projected (eq. 6-8); when no such direction exists it descends the
// energy instead. Every step is certified. The motion is A's trajectory followed by B's reversed.
//
// When the fronts stop getting closer, the walk is stuck: the fallback unfolds both fronts from where
// they stopped and joins the unfolded forms (interpolation_route.h, the route the editor steps too).
#include <functional>
#include <string>
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/skeleton.h"
#include "solver/certify.h"
#include "solver/constraints.h"
#include "solver/energy.h"
#include "solver/unfold.h"

namespace untangle::solver {

struct InterpolateOptions {
  double step = 0.05;            // beta, radians (joint-coordinate norm)
  double meet_tolerance = 0.05;  // fronts this close try to join by one certified straight step
  int max_iterations = 20000;
  int stall_window = 400;        // iterations without the gap shrinking by 1% mean stuck
  double keep_clearance = 0.5;
  double look_ahead = kLookAhead;  // certified_step's most (LookAhead); 1 takes only what the start certifies
  bool allow_fallback = true;
  std::vector<Pin> pins;
  ProjectionOptions projection;
  BroadPhase broad_phase;  // per front, as asked (energy.h: no automatic switch); the fallback's unfolding has its own in `unfold`
  UnfoldOptions unfold;  // for the fallback route
  // Asked before each iteration (and passed to the fallback's unfolding); false stops the search,
  // which then fails with InterpolateResult::stopped set. See UnfoldOptions::keep_going.
  std::function<bool()> keep_going;
};

enum class Route { kDirect, kThroughUnfolded, kFailed };
const char* route_name(Route route);

// One front pair, steppable for the editor's solver thread.
class Interpolator {
 public:
  Interpolator(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& a, const VecX& b,
               InterpolateOptions options);

  // One iteration; false once the fronts met, or the walk is stuck or out of iterations.
  bool step();

  bool met() const { return met_; }
  bool stuck() const { return stuck_; }
  int iterations() const { return iterations_; }
  double gap() const;  // joint-coordinate distance between the fronts (free coordinates)
  const VecX& front(int i) const { return fronts_[i].trajectory.back(); }
  const std::vector<VecX>& trajectory(int i) const { return fronts_[i].trajectory; }
  double energy(int i) const { return fronts_[i].sample.energy; }
  double min_clearance() const;
  // A's trajectory then B's reversed (complete once met()).
  std::vector<VecX> joined_path() const;

 private:
  struct Front {
    std::vector<VecX> trajectory;
    EnergySample sample;
    VecX gradient;
    std::vector<double> clearances;
    LookAhead look;
  };
  void evaluate(int front);

  const rig::Skeleton& skeleton_;
  // One energy per front: its frames() are that front's, and a broad phase's snapshot follows one walk.
  RepulsiveEnergy energies_[2];
  MotionChecker checker_;  // certifies the steps and the meeting step
  InterpolateOptions options_;
  std::vector<int> held_;  // coordinates that never move
  Front fronts_[2];
  mutable VecX gap_;       // scratch of gap()
  VecX delta_, dq_;        // scratch of step()
  StepEnd end_;            // scratch of step()
  int iterations_ = 0;
  bool met_ = false;
  bool stuck_ = false;
  double best_gap_;
  int best_gap_iteration_ = 0;
};

struct InterpolateResult {
  std::vector<VecX> path;  // front() == a and back() == b exactly, when success
  Route route = Route::kFailed;
  bool success = false;
  int iterations = 0;
  double gap = 0.0;         // what was left between the fronts when it failed
  bool stopped = false;     // keep_going said stop
  std::string detail;       // a sentence on what happened
};

InterpolateResult interpolate(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& a, const VecX& b,
                              const InterpolateOptions& options = {});

// Coordinates that never move (root, locked axes) blended from path.front() to path.back()
// along the path's arc length, so that a motion between poses whose roots differ ends on both.
void blend_fixed_coordinates(const rig::Skeleton& skeleton, const VecX& a, const VecX& b, std::vector<VecX>& path);

}  // namespace untangle::solver

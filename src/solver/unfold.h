#pragma once
// Unfolding (section 3.2): walk the pose down the repulsive energy, with pins and joint limits
// projected out (eq. 3-5), every step certified (certify.h) so no limb passes through another.
//
// The Unfolder steps one at a time so the editor's solver thread can stream it; unfold() runs it
// to the end for the CLI.
#include <functional>
#include <string>
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/skeleton.h"
#include "solver/certify.h"
#include "solver/constraints.h"
#include "solver/energy.h"

namespace untangle::solver {

struct UnfoldOptions {
  double step = 0.05;            // largest step, radians (joint-coordinate norm)
  double min_step = 1e-4;        // below this the walk has settled
  int max_steps = 4000;
  double settle_tolerance = 1e-5;  // relative energy drop per step under which the walk has settled
  int settle_window = 30;          // ... over this many steps
  double keep_clearance = 0.5;     // a step may use at most half of the current clearance
  // "Untangle" rather than "unfold fully": stop as soon as every pair is clear by at least this
  // much (metres). 0 walks on until the energy settles (the paper's behaviour).
  double until_clear = 0.0;
  std::vector<Pin> pins;
  ProjectionOptions projection;
  // Off: the exact energy at every step. On: far pairs reuse their last exact term (energy.h).
  // Switched on for a body of auto_from_pairs pairs or more (unfold_broad_phase).
  BroadPhase broad_phase;
  // Asked before each step of unfold(); false stops the walk (kStopped). How the caller bounds
  // the walk beyond max_steps, such as untangle-cli's wall-time limit (the solver keeps no clock).
  std::function<bool()> keep_going;
};

enum class StopReason {
  kRunning,
  kConverged,      // the energy settled at a minimum
  kLimitsReached,  // settled with joints held at their limits
  kStuck,          // no admissible step could lower the energy
  kIterationCap,   // max_steps reached while still descending
  kTouching,       // the start pose already touches or intersects
  kClear,          // every pair is clear by UnfoldOptions::until_clear
  kStopped,        // keep_going said stop
};

// A short name for logs and JSON ("limits reached").
const char* stop_reason_name(StopReason reason);
// The stop in plain words for the person who pressed the button, with what it means
// ("stopped: every pair is clear by at least 20 mm").
std::string stop_reason_sentence(StopReason reason, const UnfoldOptions& options);

class Unfolder {
 public:
  Unfolder(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& start, UnfoldOptions options);

  // One step; returns true when it moved the pose (the walk may have settled with it: reason()
  // then says so) and false, without moving, once the walk has stopped.
  bool step();

  const VecX& pose() const { return q_; }
  double energy() const { return sample_.energy; }
  double min_clearance() const { return sample_.min_clearance; }
  int steps() const { return steps_; }
  StopReason reason() const { return reason_; }
  int active_limits() const { return active_limits_; }
  const UnfoldOptions& options() const { return options_; }

 private:
  // Sets reason_ to kClear when until_clear is set and every pair is clear by it.
  bool clear_enough();

  const rig::Skeleton& skeleton_;
  RepulsiveEnergy energy_;
  MotionChecker checker_;  // certifies the steps
  UnfoldOptions options_;
  VecX q_, gradient_;
  EnergySample sample_;
  std::vector<double> clearances_;
  VecX dq_;      // scratch of step(), kept to spare allocations
  StepEnd end_;  // the step's end, evaluated (certified_step)
  LookAhead look_;
  int snapshot_ = 0;  // the broad phase's snapshot sample_ was computed under
  std::vector<double> history_;  // energy per accepted step
  double step_length_;
  int steps_ = 0;
  int active_limits_ = 0;
  StopReason reason_ = StopReason::kRunning;
};

struct UnfoldResult {
  std::vector<VecX> path;        // every accepted state, path[0] = start
  std::vector<double> energy;    // per state
  std::vector<double> clearance;  // per state, minimum over pairs
  StopReason reason = StopReason::kRunning;
};

UnfoldResult unfold(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& start,
                    const UnfoldOptions& options = {});

}  // namespace untangle::solver

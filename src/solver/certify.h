#pragma once
// Certified motion (clearance_bound.h has the bound): checking a keyed motion or a path at every
// instant, and the solver's certified step.
#include <functional>
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/motion.h"
#include "rig/skeleton.h"
#include "solver/clearance_bound.h"
#include "solver/energy.h"

namespace untangle::solver {

// Why a check ended without deciding: the motion is then neither shown clean nor shown to touch.
enum class CheckStop {
  kNone,     // decided
  kBudget,   // CheckBudget::poses_per_interval poses were evaluated inside one key interval
  kFloor,    // a sub-interval kCheckFloor of its key interval wide could still not be certified
  kStopped,  // CheckBudget::keep_going said stop
};

// The narrowest sub-interval the bisection splits, as a fraction of its key interval (2^-30):
// below it a float key time cannot tell instants apart, and a clearance that needs a finer split
// is a graze the bound cannot settle.
constexpr double kCheckFloor = 1.0 / (1 << 30);

// What one check may spend: bisection is exponential in the worst case (a pair grazing while a
// joint twists keeps every sub-interval open), so each key interval gets a bounded number of poses.
struct CheckBudget {
  static constexpr int kDefaultPosesPerInterval = 20000;
  int poses_per_interval = kDefaultPosesPerInterval;
  std::function<bool()> keep_going;  // asked before each pose; false stops the check (kStopped)
};

struct MotionCheck {
  bool intersection_free = true;     // no clearance at or below the margin anywhere (false when stopped)
  CheckStop stop = CheckStop::kNone;  // not kNone: undecided, stopped in [stop_t0, stop_t1]
  double stop_t0 = 0.0, stop_t1 = 0.0;
  double min_clearance = 0.0;        // smallest clearance seen: every pair at the keys, the pairs still open in between (metres)
  double min_clearance_time = 0.0;   // seconds (or pose index for paths)
  double first_contact_time = -1.0;  // when not intersection-free: first instant found at/below the margin
  int contact_pair = -1;             // index into Body::pairs
  int checked_instants = 0;
  bool decided() const { return stop == CheckStop::kNone; }
};

// Checks motions at every instant: keys are evaluated, and each interval between them is accepted
// once (D(start) + D(end) - B) / 2 > margin for every pair, which rules out any clearance at or
// below `margin` inside it; otherwise it is bisected, down to kCheckFloor and within `budget`.
// With margin 0, a failed decided check means contact. Holds scratch buffers: one instance per thread.
class MotionChecker {
 public:
  MotionChecker(const rig::Skeleton& skeleton, const rig::Body& body);

  // A keyed motion as glTF plays it: per-joint slerp (or hold) between keys.
  MotionCheck check_keyed(const rig::KeyedMotion& motion, double margin = 0.0, const CheckBudget& budget = {}) const;
  // A polyline of poses joined by straight steps in joint coordinates.
  MotionCheck check_path(const std::vector<VecX>& path, double margin = 0.0, const CheckBudget& budget = {}) const;
  // One straight step whose endpoint clearances (#pairs) are already known; cheap when certified at once.
  bool step_clear(const VecX& a, const std::vector<double>& clearance_a, const VecX& b,
                  const std::vector<double>& clearance_b, double margin) const;
  // The same for a step b - a that is `share` of a step whose pair bounds are `step_bounds`
  // (step_bounds of it), so that they are not summed again.
  bool step_clear(const VecX& a, const std::vector<double>& clearance_a, const VecX& b,
                  const std::vector<double>& clearance_b, double margin, const std::vector<double>& step_bounds,
                  double share) const;
  // Every pair's ClearanceBound of the straight step dq, into `bounds` (#pairs).
  void step_bounds(const VecX& dq, std::vector<double>& bounds) const;

  const RepulsiveEnergy& energy() const { return energy_; }
  const ClearanceBound& bound() const { return bound_; }

 private:
  const rig::Skeleton& skeleton_;
  const rig::Body& body_;
  RepulsiveEnergy energy_;
  ClearanceBound bound_;
  std::vector<int> all_pairs_;
  mutable std::vector<double> turn_, bounds_;  // scratch of step_bounds and step_clear
};

// The end of a solver step, evaluated: what the next step starts from.
struct StepEnd {
  VecX q;
  EnergySample sample;
  VecX gradient;
  std::vector<double> clearances;
};

// How many times the fraction certified from the start alone a step first tries (see certified_step).
constexpr double kLookAhead = 8.0;

// A walk's look-ahead, carried from step to step: doubled (up to `most`) after a step that looked
// ahead or did not need to, halved after a refused one and skipped below 2, so that a walk pressed
// into a tight spot stops paying an evaluation for look-aheads that keep being refused.
struct LookAhead {
  explicit LookAhead(double most = kLookAhead) : most(most), factor(most) {}
  double most;
  double factor;
  std::vector<double> step_bounds;  // scratch of certified_step: its step's pair bounds
};

// The solver's certified step, the one unfolding and interpolation take: from q (its clearances and
// energy known) along dq. certified_fraction alone is tiny where a limb slides past another (the
// bound counts all of a step's motion as approach), so the step first looks ahead: look.factor times
// that fraction (at most all of dq) is taken when `checker` certifies it (step_clear: its two ends,
// bisected over the pairs they leave open), no pair ends closer than (1 - keep) of its clearance at
// q, and the energy does not rise; otherwise the fraction certified from q alone is taken. Returns
// the fraction of dq taken; `end` is its pose, evaluated with `energy` (so that energy.frames() are
// the end's).
double certified_step(const RepulsiveEnergy& energy, const MotionChecker& checker, const VecX& q,
                      const std::vector<double>& clearances, double energy_at_q, const VecX& dq, double keep,
                      StepEnd& end, LookAhead& look);

// Convenience wrappers that build a MotionChecker.
MotionCheck check_keyed_motion(const rig::Skeleton& skeleton, const rig::Body& body,
                               const rig::KeyedMotion& motion, double margin = 0.0);
MotionCheck check_path(const rig::Skeleton& skeleton, const rig::Body& body, const std::vector<VecX>& path,
                       double margin = 0.0);

}  // namespace untangle::solver

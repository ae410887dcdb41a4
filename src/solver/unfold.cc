#include "solver/unfold.h"

#include <cmath>
#include <sstream>

namespace untangle::solver {

const char* stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::kRunning: return "running";
    case StopReason::kConverged: return "converged";
    case StopReason::kLimitsReached: return "limits reached";
    case StopReason::kStuck: return "stuck";
    case StopReason::kIterationCap: return "iteration cap";
    case StopReason::kTouching: return "start pose intersects";
    case StopReason::kClear: return "clear";
    case StopReason::kStopped: return "stopped by its caller";
  }
  return "unknown";
}

std::string stop_reason_sentence(StopReason reason, const UnfoldOptions& options) {
  std::ostringstream m;
  switch (reason) {
    case StopReason::kRunning: return "running";
    case StopReason::kClear:
      m << "stopped: every pair is clear by at least " << std::lround(1000.0 * options.until_clear)
        << " mm (Untangle's margin)";
      return m.str();
    case StopReason::kConverged: return "stopped: the energy reached its minimum; no step lowers it further";
    case StopReason::kLimitsReached:
      return "stopped: every joint has reached a limit or a pin; energy no longer falls";
    case StopReason::kStuck: return "stopped: no step could lower the energy without limbs touching";
    case StopReason::kIterationCap:
      m << "stopped at the step limit (" << options.max_steps << " steps) while the energy was still falling";
      return m.str();
    case StopReason::kTouching: return "cannot start: limbs already touch; separate them first";
    case StopReason::kStopped: return "stopped by its caller's budget (the time limit) before the energy settled";
  }
  return "stopped";
}

bool Unfolder::clear_enough() {
  if (options_.until_clear <= 0.0 || sample_.min_clearance < options_.until_clear) return false;
  reason_ = StopReason::kClear;
  return true;
}

Unfolder::Unfolder(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& start, UnfoldOptions options)
    : skeleton_(skeleton),
      energy_(skeleton, body, unfold_broad_phase(options.broad_phase, body)),
      checker_(skeleton, body),
      options_(std::move(options)),
      q_(start),
      step_length_(options_.step) {
  sample_ = energy_.evaluate_with_gradient(q_, gradient_, &clearances_);
  snapshot_ = energy_.snapshots();
  if (!std::isfinite(sample_.energy)) reason_ = StopReason::kTouching;
  else clear_enough();
  history_.push_back(sample_.energy);
}

bool Unfolder::step() {
  if (reason_ != StopReason::kRunning) return false;
  if (steps_ >= options_.max_steps) {
    reason_ = StopReason::kIterationCap;
    return false;
  }
  const Projection projected =
      project_step(skeleton_, energy_.frames(), q_, -gradient_, options_.pins, nullptr, options_.projection);
  active_limits_ = projected.active_limits;
  const double norm = projected.step.norm();
  if (norm < 1e-12 || projected.step.dot(gradient_) >= 0.0) {
    reason_ = active_limits_ > 0 ? StopReason::kLimitsReached : StopReason::kConverged;
    return false;
  }
  // Try the current step length; halve until the energy drops (the step is always certified).
  const RepulsiveEnergy& e = energy_;
  for (;;) {
    dq_ = projected.step * (step_length_ / norm);
    dq_ *= limit_fraction(skeleton_, q_, dq_);
    dq_ *= certified_step(e, checker_, q_, clearances_, sample_.energy, dq_, options_.keep_clearance, end_, look_);
    EnergySample& trial = end_.sample;
    if (e.snapshots() != snapshot_) {
      // Under the broad phase a new snapshot changed the far pairs' terms: the energy to beat is
      // the current pose's under it (energies compare within one snapshot), and the candidate is
      // evaluated once more so that frames() are its own. A further snapshot in between is let
      // be: the two then differ by at most the broad phase's stated error.
      sample_.energy = e.evaluate(q_).energy;
      trial = e.evaluate_with_gradient(end_.q, end_.gradient, &end_.clearances);
      snapshot_ = e.snapshots();
    }
    if (trial.energy < sample_.energy && dq_.norm() > 0.0) {
      q_.swap(end_.q);
      clearances_.swap(end_.clearances);
      gradient_.swap(end_.gradient);
      sample_ = trial;
      step_length_ = std::min(options_.step, step_length_ * 1.25);
      break;
    }
    step_length_ *= 0.5;
    if (step_length_ < options_.min_step) {
      reason_ = active_limits_ > 0 ? StopReason::kLimitsReached : StopReason::kConverged;
      return false;
    }
  }
  ++steps_;
  history_.push_back(sample_.energy);
  if (clear_enough()) return true;  // this step counts; the next call reports the stop
  const int w = options_.settle_window;
  if (static_cast<int>(history_.size()) > w) {
    const double before = history_[history_.size() - 1 - w];
    const double drop = (before - sample_.energy) / (before * w);
    // This step still counts; the next call reports the stop.
    if (drop < options_.settle_tolerance) reason_ = active_limits_ > 0 ? StopReason::kLimitsReached : StopReason::kConverged;
  }
  return true;
}

UnfoldResult unfold(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& start,
                    const UnfoldOptions& options) {
  Unfolder unfolder(skeleton, body, start, options);
  UnfoldResult result;
  result.path.push_back(unfolder.pose());
  result.energy.push_back(unfolder.energy());
  result.clearance.push_back(unfolder.min_clearance());
  bool stopped = false;
  while (!(stopped = options.keep_going && !options.keep_going()) && unfolder.step()) {
    result.path.push_back(unfolder.pose());
    result.energy.push_back(unfolder.energy());
    result.clearance.push_back(unfolder.min_clearance());
  }
  result.reason = stopped ? StopReason::kStopped : unfolder.reason();
  return result;
}

}  // namespace untangle::solver

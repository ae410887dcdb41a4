#include "solver/smoother.h"

#include <cmath>

namespace untangle::solver::smoothing {

namespace {

// A straight step keeps its margin at samples at most kSampleSpacing radians apart (about two output
// frames), and is certified above kCertifiedShare of the margin between them. Asking the bound to
// prove the whole margin is what made certification costly: a shortcut passes just above it where it
// is tight, and there the bisection must split the step until its bound is below that last
// millimetre. The samples also reject most failing shortcuts before any bisection.
constexpr double kSampleSpacing = 0.1;
constexpr double kCertifiedShare = 0.5;
// Pins drift along any straight step, so a pinned run's steps are sampled at least this finely.
constexpr int kPinnedPieces = 6;

}  // namespace

// A straight step that keeps `margin` at its samples (kSampleSpacing apart, kPinnedPieces at least
// when pinned), is certified above kCertifiedShare of it (when certify_steps_), and keeps the pins
// at its samples. Each
// sample is judged from the one before (moved_clear: exact only for the pairs the motion bound
// leaves within the margin), which decides exactly as evaluating it whole would.
bool Smoother::straight(Pose& a, Pose& b, double margin) const {
  clearances(a);
  clearances(b);
  const VecX d = b.q - a.q;
  const int pieces = std::max(pins_.empty() ? 1 : kPinnedPieces, static_cast<int>(std::ceil(d.norm() / kSampleSpacing)));
  // The samples are a piece of d apart: each takes that share of d's bounds (certify.h).
  checker_.step_bounds(d, straight_bounds_);
  const double piece = 1.0 / pieces;
  Pose* from = &a;
  for (int i = 1; i < pieces; ++i) {
    Pose& sample = samples_[i % 2];
    sample.q = a.q + d * (static_cast<double>(i) / pieces);
    sample.known = false;
    if (!holds_pins(sample.q) || !moved_clear(*from, sample, margin, straight_bounds_, piece)) return false;
    from = &sample;
  }
  return !certify_steps_ || checker_.step_clear(a.q, a.c, b.q, b.c, kCertifiedShare * margin, straight_bounds_, 1.0);
}

// Whether `to` (moved from `from`) is clear above `margin`, filling to.c with lower bounds on its
// clearances (bound_from).
bool Smoother::moved_clear(Pose& from, Pose& to, double margin) const {
  clearances(from);
  return bound_from(from, to, margin) > margin;
}

bool Smoother::moved_clear(Pose& from, Pose& to, double margin, const std::vector<double>& step_bounds,
                           double share) const {
  clearances(from);
  return bound_from(from, to, margin, step_bounds, share) > margin;
}

double Smoother::bound_from(const Pose& from, Pose& to, double exact_below) const {
  checker_.step_bounds(to.q - from.q, bounds_);
  return bound_from(from, to, exact_below, bounds_, 1.0);
}

// Fills to.c with lower bounds on its clearances: `from`'s (known) less how far the move can bring
// each pair closer (share times step_bounds, the ClearanceBound of a step the move is that share
// of), exact (clearances_of) only for the pairs those bounds leave at or below `exact_below`.
// Returns the least of the exact ones (infinity when there are none).
double Smoother::bound_from(const Pose& from, Pose& to, double exact_below, const std::vector<double>& step_bounds,
                            double share) const {
  to.c.resize(from.c.size());
  open_.clear();
  for (size_t k = 0; k < step_bounds.size(); ++k) {
    to.c[k] = from.c[k] - share * step_bounds[k];
    if (to.c[k] <= exact_below) open_.push_back(static_cast<int>(k));
  }
  to.known = true;
  return open_.empty() ? std::numeric_limits<double>::infinity()
                       : checker_.energy().clearances_of(to.q, open_, to.c).min_clearance;
}

}  // namespace untangle::solver::smoothing

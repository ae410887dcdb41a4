// Smoothing's last stage on each level of frames: relaxing the corners the stages before left.
#include "solver/smoother.h"

#include <cmath>
#include <limits>

#include "solver/polyline.h"

namespace untangle::solver::smoothing {

namespace {

// Relaxation moves a frame this far toward its neighbours' midpoint (or half as far when that is not
// clear): past the halfway point, so a corner spreads in fewer sweeps. Sweeps stop once the
// sharpest corner has not come down by kRelaxProgressDeg over kRelaxPatience sweeps: what is left
// is held by an obstacle, not by too few sweeps.
constexpr double kRelaxRate = 0.85;
constexpr double kRelaxProgressDeg = 0.25;
constexpr int kRelaxPatience = 12;
// The push's energy gradient is the costly part of a move (clearances come from bounds, exact only
// for the pairs the bounds leave in doubt); it turns slowly along a sweep, so a frame reuses it for
// this many moves.
constexpr int kRelaxGradientMoves = 4;

// Whether a frame has moved from `original`, its pose before its first move (empty: never moved).
bool moved_since(const Pose& now, const Pose& original) { return original.q.size() != 0 && now.q != original.q; }

}  // namespace

// Spreads what sharp corners remain after resampling: frames turning by more than `threshold`
// (and their neighbours) move toward their neighbours' midpoint, plus a push down the energy so the
// band can bulge away from the obstacle it bends around instead of cutting into it. A move is kept
// when the frame stays clear above its margin (fixed from its clearance before relaxing, so
// repeated moves cannot ratchet the clearance down; moved_clear, so a moved frame's clearances are
// lower bounds, which certify as soundly as exact ones); the steps are certified once, after the sweeps
// (certify_relaxed), not after every move. A frame whose move was refused waits until a neighbour
// moves; sweeps stop when the sharpest corner stops coming down.
void Smoother::relax_corners(std::vector<Pose>& p, double threshold_deg, int iterations) const {
  const size_t n = p.size();
  if (n < 3) return;
  // Each frame's margin from its clearance before relaxing, worked out when the frame is first
  // moved or certified (certify_relaxed); NaN until then.
  std::vector<double> margin(n, std::numeric_limits<double>::quiet_NaN());
  auto margin_of = [&](size_t i) {
    if (std::isnan(margin[i])) margin[i] = kept(0.5 * least_of(clearances(p[i])));
    return margin[i];
  };
  // Each frame as it was before its first move (empty until then), to go back to: most frames
  // never move, and copying every one's clearances cost a tenth of the relaxation.
  std::vector<Pose> original(n);
  Pose candidate;  // the move being tried; its buffers are reused from move to move
  std::vector<VecX> gradient(n);
  std::vector<bool> waiting(n, false);
  std::vector<int> moves_since_gradient(n, 0);
  double best_worst = std::numeric_limits<double>::infinity();
  int best_sweep = 0;
  // Each frame's turn, worked out again only when it or a neighbour has moved: most frames of a
  // sweep stay where they are.
  std::vector<double> turn(n, 0.0);
  std::vector<bool> turn_stale(n, true);
  for (int it = 0; it < iterations; ++it) {
    std::vector<bool> pick(n, false);
    double worst = 0.0;
    for (size_t i = 1; i + 1 < n; ++i) {
      if (turn_stale[i]) turn[i] = turn_deg(p[i - 1].q, p[i].q, p[i + 1].q);
      turn_stale[i] = false;
      worst = std::max(worst, turn[i]);
      if (turn[i] > threshold_deg) pick[i - 1] = pick[i] = pick[i + 1] = true;
    }
    // Every way out of the sweeps goes through certify_relaxed below: frames moved in earlier
    // sweeps have steps no one has certified yet.
    if (worst <= threshold_deg) break;
    if (worst < best_worst - kRelaxProgressDeg) {
      best_worst = worst;
      best_sweep = it;
    } else if (it - best_sweep >= kRelaxPatience) {
      break;
    }
    bool moved = false;
    for (size_t i = 1; i + 1 < n; ++i) {
      if (!pick[i] || waiting[i]) continue;
      if (gradient[i].size() == 0) {
        // The same evaluation gives the frame its exact clearances. A moved frame had only lower
        // bounds, each move's bound taken off the last; exact ones leave moved_clear fewer pairs
        // to evaluate (on the bench pairs 4.6 a move against 7.8, and a tenth of the smoothing),
        // and decide nothing differently: moved_clear evaluates whatever its bounds leave in doubt.
        checker_.energy().evaluate_with_gradient(p[i].q, gradient[i], &p[i].c);
        p[i].known = true;
      }
      const VecX pull = 0.5 * (p[i - 1].q + p[i + 1].q) - p[i].q;
      const double g = gradient[i].norm();
      const VecX push = g > 0.0 ? VecX(-gradient[i] * (pull.norm() / g)) : VecX(VecX::Zero(pull.size()));
      waiting[i] = true;
      for (double rate : {kRelaxRate, 0.5 * kRelaxRate}) {
        const VecX moved_q = p[i].q + rate * (pull + push);
        const VecX q = pins_.empty() ? rig::clamp_to_limits(skeleton_, moved_q) : hold_pins(skeleton_, moved_q, pins_);
        if (!holds_pins(q)) continue;
        candidate.q = q;
        candidate.known = false;
        if (!moved_clear(p[i], candidate, margin_of(i))) continue;
        std::swap(p[i], candidate);
        if (original[i].q.size() == 0) original[i] = std::move(candidate);
        if (++moves_since_gradient[i] >= kRelaxGradientMoves) {
          gradient[i].resize(0);  // recomputed when the frame is next picked
          moves_since_gradient[i] = 0;
        }
        waiting[i - 1] = waiting[i] = waiting[i + 1] = false;
        turn_stale[i - 1] = turn_stale[i] = turn_stale[i + 1] = true;
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
  // certify_relaxed reads the margins on both sides of every moved frame.
  for (size_t i = 1; i + 1 < n; ++i)
    if (moved_since(p[i], original[i]))
      for (size_t k : {i - 1, i, i + 1}) margin_of(k);
  certify_relaxed(p, original, margin);
}

// Every step of the relaxed frames certified above its frames' margins: a frame beside a step that
// is not goes back to where it was before relaxing (those steps were certified), until all are.
void Smoother::certify_relaxed(std::vector<Pose>& p, const std::vector<Pose>& original,
                               const std::vector<double>& margin) const {
  const size_t n = p.size();
  std::vector<bool> moved(n), certified(n - 1, false);
  for (size_t i = 0; i < n; ++i) moved[i] = moved_since(p[i], original[i]);
  for (bool reverted = true; reverted;) {
    reverted = false;
    for (size_t k = 0; k + 1 < n; ++k) {
      if (certified[k] || (!moved[k] && !moved[k + 1])) continue;
      if (straight(p[k], p[k + 1], std::min(margin[k], margin[k + 1]))) {
        certified[k] = true;
        continue;
      }
      for (size_t i : {k, k + 1}) {
        if (!moved[i]) continue;
        p[i] = original[i];
        moved[i] = false;
        if (i > 0) certified[i - 1] = false;
        if (i + 1 < n) certified[i] = false;
      }
      reverted = true;
    }
  }
}

}  // namespace untangle::solver::smoothing

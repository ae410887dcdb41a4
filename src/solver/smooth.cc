#include "solver/smooth.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/certify.h"
#include "solver/energy.h"
#include "solver/pin_hold.h"

namespace untangle::solver {

namespace {

// Raw solver paths are dense (steps of a few milliradians near obstacles). The least clearance
// over a run only sets how much margin a shortcut may give up there, so it is read from every
// kRawStride-th pose rather than from all of them.
constexpr int kRawStride = 16;
// Corners flatter than this (degrees) are not cut: what a cut would gain no player shows.
constexpr double kFlatCornerDeg = 1.0;
// Nor are corners between two pieces shorter than this many output frame spacings: the frames
// resampled across them already split the turn, and later Chaikin rounds would only refine it.
constexpr double kFineCutFrames = 2.0;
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
// A straight step keeps its margin at samples at most kSampleSpacing radians apart (about two output
// frames), and is certified above kCertifiedShare of the margin between them. Asking the bound to
// prove the whole margin is what made certification costly: a shortcut passes just above it where it
// is tight, and there the bisection must split the step until its bound is below that last
// millimetre. The samples also reject most failing shortcuts before any bisection.
constexpr double kSampleSpacing = 0.1;
constexpr double kCertifiedShare = 0.5;
// Pins drift along any straight step, so a pinned run's steps are sampled at least this finely.
constexpr int kPinnedPieces = 6;
// The shortcut's corners are spread on frames kCoarseFrames output spacings apart first: there a
// sweep carries a corner kCoarseFrames times as far for as many fewer moves (relaxation spreads a
// corner like diffusion, so the sweeps it needs grow with the square of its width in frames). The
// coarse frames are relaxed until none turns by more than kCoarseTurnShare of kCoarseFrames times
// the output threshold, then cut (SmoothOptions::corner_cuts Chaikin rounds) and resampled at the
// output spacing, where a last relaxation takes what is left. (Cutting the shortcut's corners
// before the coarse frames as well cost 9-17% more on the bench pairs, for corners within 0.3
// degrees of these: rounder on two pairs, sharper on four.)
constexpr double kCoarseFrames = 4.0;
constexpr double kCoarseTurnShare = 0.5;
// Clearances a resampled frame reads from bounds are exact below this many margins (resample).
constexpr double kBoundedExactShare = 2.0;
// How far (metres) a smoothed pose may let a pin drift, or as far as the raw path did if more.
constexpr double kPinSlack = 0.001;

// A pose with the clearance of every pair (#pairs), so that no stage evaluates a pose twice.
// Resampled frames get theirs only when a stage reads them (Smoother::clearances): most output
// frames lie on one certified piece and are never moved, and are never evaluated.
struct Pose {
  VecX q;
  std::vector<double> c;
  bool known = false;  // c is filled
};

std::vector<VecX> poses_of(const std::vector<Pose>& path) {
  std::vector<VecX> out;
  out.reserve(path.size());
  for (const Pose& p : path) out.push_back(p.q);
  return out;
}

double least_of(const std::vector<double>& c) {
  return c.empty() ? std::numeric_limits<double>::infinity() : *std::min_element(c.begin(), c.end());
}

class Smoother {
 public:
  // margin: the clearance a smoothed step keeps where the raw path had more than that.
  Smoother(const rig::Skeleton& skeleton, const rig::Body& body, double margin, std::vector<rig::Pin> pins,
           double pin_tolerance)
      : skeleton_(skeleton), checker_(skeleton, body), margin_(margin), pins_(std::move(pins)),
        pin_tolerance_(pin_tolerance) {}

  // The margin a stage keeps where `local` is what it may give up to: never above the smoothing's
  // margin, never below the floor.
  double kept(double local) const { return std::max(floor_, std::min(margin_, local)); }
  // From here on no stage comes closer than `path` came anywhere (or the margin, if that is less):
  // the coarse stages cut the shortcut's corners far, and without a floor each would give up half
  // the clearance of the last.
  void hold_floor(const std::vector<Pose>& path) {
    floor_ = margin_;
    for (const Pose& p : path) floor_ = std::min(floor_, least_of(p.c));
  }
  Pose pose(const VecX& q) const {
    Pose p{q, {}, false};
    clearances(p);
    return p;
  }
  const std::vector<double>& clearances(Pose& p) const {
    if (!p.known) checker_.energy().evaluate(p.q, &p.c);
    p.known = true;
    return p.c;
  }

  bool holds_pins(const VecX& q) const {
    return pins_.empty() || worst_pin_drift(skeleton_, q, pins_, pin_frames_) <= pin_tolerance_;
  }

  // A straight step that keeps `margin` at its samples (kSampleSpacing apart, kPinnedPieces at least
  // when pinned), is certified above kCertifiedShare of it, and keeps the pins at its samples. Each
  // sample is judged from the one before (moved_clear: exact only for the pairs the motion bound
  // leaves within the margin), which decides exactly as evaluating it whole would.
  bool straight(Pose& a, Pose& b, double margin) const {
    clearances(a);
    clearances(b);
    const VecX d = b.q - a.q;
    const int pieces = std::max(pins_.empty() ? 1 : kPinnedPieces, static_cast<int>(std::ceil(d.norm() / kSampleSpacing)));
    Pose* from = &a;
    for (int i = 1; i < pieces; ++i) {
      Pose& sample = samples_[i % 2];
      sample.q = a.q + d * (static_cast<double>(i) / pieces);
      sample.known = false;
      if (!holds_pins(sample.q) || !moved_clear(*from, sample, margin)) return false;
      from = &sample;
    }
    return checker_.step_clear(a.q, a.c, b.q, b.c, kCertifiedShare * margin);
  }

  std::vector<Pose> shortcut(const std::vector<VecX>& path) const;
  std::vector<Pose> round_corners(std::vector<Pose> p, int iterations, double spacing) const;
  std::vector<Pose> resample(const std::vector<Pose>& path, int count) const;
  void relax_corners(std::vector<Pose>& p, double threshold_deg, int iterations) const;
  bool moved_clear(Pose& from, Pose& to, double margin) const;
  double bound_from(const Pose& from, Pose& to, double exact_below) const;
  void certify_relaxed(std::vector<Pose>& p, const std::vector<Pose>& original, const std::vector<double>& margin) const;

 private:
  const rig::Skeleton& skeleton_;
  MotionChecker checker_;
  double margin_;
  double floor_ = 0.0;
  std::vector<rig::Pin> pins_;
  double pin_tolerance_;
  mutable rig::JointFrames pin_frames_;
  mutable std::vector<int> open_;  // scratch of moved_clear
  mutable std::vector<double> turn_, bounds_;
  mutable Pose samples_[2];  // scratch of straight
};

// Greedy: from each kept pose, jump to a far later pose in reach. The first jump tried is the whole
// rest of the path, later ones twice the last jump (jumps grow while they are certified and halve
// while they are not). A shortcut keeps the margin, or 90% of the least clearance the raw path had
// over the run it replaces.
std::vector<Pose> Smoother::shortcut(const std::vector<VecX>& path) const {
  const int last = static_cast<int>(path.size()) - 1;
  std::vector<double> sampled;  // min clearance of path[kRawStride * s]
  for (int k = 0; k <= last; k += kRawStride) sampled.push_back(checker_.energy().evaluate(path[k]).min_clearance);
  std::vector<Pose> out{pose(path.front())};
  auto fits = [&](int i, Pose& to, int j) {
    double least = std::min(least_of(out.back().c), least_of(to.c));
    for (int s = (i + kRawStride - 1) / kRawStride; s * kRawStride <= j; ++s) least = std::min(least, sampled[s]);
    return straight(out.back(), to, std::min(margin_, 0.9 * least));
  };
  int i = 0, reach = last;
  while (i < last) {
    int jump = std::min(reach, last - i);
    const int first_try = jump;
    Pose to = pose(path[i + jump]);
    while (jump > 1 && !fits(i, to, i + jump)) {
      jump /= 2;
      to = pose(path[i + jump]);
    }
    // A jump certified at the first try may reach further.
    while (jump == first_try && jump < last - i) {
      const int longer = std::min(2 * jump, last - i);
      Pose further = pose(path[i + longer]);
      if (!fits(i, further, i + longer)) break;
      jump = longer;
      to = std::move(further);
    }
    i += jump;
    out.push_back(std::move(to));
    reach = 2 * jump;
  }
  return out;
}

// Chaikin corner cutting: each interior vertex V is replaced by two points a quarter of the way
// toward its neighbours, joined by a certified chord (a shorter cut is tried when that one is not
// clear). Every cut splits the vertex's turning angle in two; flat vertices, and vertices finer than
// the output frames (kFineCutFrames), are left as they are.
std::vector<Pose> Smoother::round_corners(std::vector<Pose> p, int iterations, double spacing) const {
  for (int it = 0; it < iterations && p.size() > 2; ++it) {
    std::vector<Pose> out{p.front()};
    for (size_t i = 1; i + 1 < p.size(); ++i) {
      Pose& v = p[i];
      bool cut = false;
      const bool fine = std::max((v.q - p[i - 1].q).norm(), (p[i + 1].q - v.q).norm()) < kFineCutFrames * spacing;
      if (!fine && turn_deg(p[i - 1].q, v.q, p[i + 1].q) >= kFlatCornerDeg) {
        const double margin = kept(0.5 * least_of(clearances(v)));
        for (double ratio : {0.25, 0.125, 0.0625}) {
          const VecX left_q = v.q + ratio * (p[i - 1].q - v.q);
          const VecX right_q = v.q + ratio * (p[i + 1].q - v.q);
          if (!holds_pins(left_q) || !holds_pins(right_q)) continue;
          // Clearances bounded from the vertex, as resample's (bound_from_piece), and exact where
          // they decide: the margin here is at most margin_.
          Pose left{left_q, {}, false}, right{right_q, {}, false};
          if (bound_from(v, left, kBoundedExactShare * margin_) <= margin) continue;
          if (bound_from(v, right, kBoundedExactShare * margin_) <= margin || !straight(left, right, margin)) continue;
          out.push_back(std::move(left));
          out.push_back(std::move(right));
          cut = true;
          break;
        }
      }
      if (!cut) out.push_back(v);
    }
    out.push_back(p.back());
    p.swap(out);
  }
  return p;
}

// Evenly spaced poses along a certified polyline. A chord that cuts one of the polyline's corners
// is kept only if it is certified too; otherwise the corner poses are put back.
std::vector<Pose> Smoother::resample(const std::vector<Pose>& path, int count) const {
  std::vector<int> piece;
  const std::vector<VecX> even = resample_along(poses_of(path), count, &piece);
  // A sample a chord starts or ends on takes its clearances from the nearer end of its piece (a
  // vertex of the polyline, evaluated), exact for the pairs within kBoundedExactShare margins:
  // below that a bound would change the margin the chord keeps (half the least clearance, up to
  // the margin), above it it cannot. On the bench pairs this took 0.1-0.4 ms off the smoothing
  // (pair 0: 6.46 -> 6.04 ms), and every motion written is the same to the byte.
  auto bound_from_piece = [&](Pose& p, int piece_end) {
    if (p.known) return;
    const Pose& start = path[piece_end - 1];
    const Pose& end = path[piece_end];
    const Pose& nearer = (p.q - start.q).squaredNorm() <= (p.q - end.q).squaredNorm() ? start : end;
    if (nearer.known) bound_from(nearer, p, kBoundedExactShare * margin_);
  };
  std::vector<Pose> out{path.front()};
  size_t previous = 0;  // the last even sample in `out`
  for (size_t i = 1; i < even.size(); ++i) {
    Pose next = i + 1 == even.size() ? path.back() : Pose{even[i], {}, false};
    if (piece[i] != piece[i - 1]) {
      Pose& from = out[previous];
      bound_from_piece(from, piece[i - 1]);
      bound_from_piece(next, piece[i]);
      const double margin = kept(0.5 * std::min(least_of(clearances(from)), least_of(clearances(next))));
      if (!straight(from, next, margin))
        for (int k = piece[i - 1]; k < piece[i]; ++k) out.push_back(path[k]);
    }
    out.push_back(std::move(next));
    previous = out.size() - 1;
  }
  return out;
}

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
  const std::vector<Pose> original = p;
  std::vector<VecX> gradient(n);
  std::vector<bool> waiting(n, false);
  std::vector<int> moves_since_gradient(n, 0);
  double best_worst = std::numeric_limits<double>::infinity();
  int best_sweep = 0;
  for (int it = 0; it < iterations; ++it) {
    std::vector<bool> pick(n, false);
    double worst = 0.0;
    for (size_t i = 1; i + 1 < n; ++i) {
      const double turn = turn_deg(p[i - 1].q, p[i].q, p[i + 1].q);
      worst = std::max(worst, turn);
      if (turn > threshold_deg) pick[i - 1] = pick[i] = pick[i + 1] = true;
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
        Pose candidate{q, {}, false};
        if (!moved_clear(p[i], candidate, margin_of(i))) continue;
        p[i] = std::move(candidate);
        if (++moves_since_gradient[i] >= kRelaxGradientMoves) {
          gradient[i].resize(0);  // recomputed when the frame is next picked
          moves_since_gradient[i] = 0;
        }
        waiting[i - 1] = waiting[i] = waiting[i + 1] = false;
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
  // certify_relaxed reads the margins on both sides of every moved frame.
  for (size_t i = 1; i + 1 < n; ++i)
    if (p[i].q != original[i].q)
      for (size_t k : {i - 1, i, i + 1}) margin_of(k);
  certify_relaxed(p, original, margin);
}

// Whether `to` (moved from `from`) is clear above `margin`, filling to.c with lower bounds on its
// clearances (bound_from).
bool Smoother::moved_clear(Pose& from, Pose& to, double margin) const {
  clearances(from);
  return bound_from(from, to, margin) > margin;
}

// Fills to.c with lower bounds on its clearances: `from`'s (known) less how far the move can bring
// each pair closer (ClearanceBound), exact (clearances_of) only for the pairs those bounds leave at
// or below `exact_below`. Returns the least of the exact ones (infinity when there are none).
double Smoother::bound_from(const Pose& from, Pose& to, double exact_below) const {
  turn_of_step(skeleton_, to.q - from.q, turn_);
  checker_.bound().pair_bounds(turn_, bounds_);
  to.c.resize(from.c.size());
  open_.clear();
  for (size_t k = 0; k < bounds_.size(); ++k) {
    to.c[k] = from.c[k] - bounds_[k];
    if (to.c[k] <= exact_below) open_.push_back(static_cast<int>(k));
  }
  to.known = true;
  return open_.empty() ? std::numeric_limits<double>::infinity()
                       : checker_.energy().clearances_of(to.q, open_, to.c).min_clearance;
}

// Every step of the relaxed frames certified above its frames' margins: a frame beside a step that
// is not goes back to where it was before relaxing (those steps were certified), until all are.
void Smoother::certify_relaxed(std::vector<Pose>& p, const std::vector<Pose>& original,
                               const std::vector<double>& margin) const {
  const size_t n = p.size();
  std::vector<bool> moved(n), certified(n - 1, false);
  for (size_t i = 0; i < n; ++i) moved[i] = p[i].q != original[i].q;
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

}  // namespace

std::vector<VecX> smooth_path(const rig::Skeleton& skeleton, const rig::Body& body, const std::vector<VecX>& path,
                              double spacing, const SmoothOptions& options) {
  if (path.size() < 3) return path;
  // Smoothed poses may let the pins drift as far as the solver's own steps did.
  double pin_tolerance = kPinSlack;
  rig::JointFrames frames;
  if (!options.pins.empty())
    for (const VecX& q : path) pin_tolerance = std::max(pin_tolerance, worst_pin_drift(skeleton, q, options.pins, frames));
  Smoother smoother(skeleton, body, options.margin, options.pins, pin_tolerance);

  const std::vector<Pose> straightened = smoother.shortcut(path);
  smoother.hold_floor(straightened);
  std::vector<Pose> coarse =
      smoother.resample(straightened, frames_for_spacing(poses_of(straightened), kCoarseFrames * spacing));
  smoother.relax_corners(coarse, kCoarseTurnShare * kCoarseFrames * options.corner_threshold_deg,
                         options.relax_iterations);
  const std::vector<Pose> refined = smoother.round_corners(coarse, options.corner_cuts, spacing);
  std::vector<Pose> frames_out = smoother.resample(refined, frames_for_spacing(poses_of(refined), spacing));
  smoother.relax_corners(frames_out, options.corner_threshold_deg, options.relax_iterations);
  return poses_of(frames_out);
}

}  // namespace untangle::solver

#include "solver/smooth.h"

#include <algorithm>
#include <cmath>

#include "solver/pin_hold.h"
#include "solver/smoother.h"

namespace untangle::solver {

namespace smoothing {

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

std::vector<VecX> poses_of(const std::vector<Pose>& path) {
  std::vector<VecX> out;
  out.reserve(path.size());
  for (const Pose& p : path) out.push_back(p.q);
  return out;
}

}  // namespace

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

}  // namespace smoothing

std::vector<VecX> smooth_path(const rig::Skeleton& skeleton, const rig::Body& body, const std::vector<VecX>& path,
                              double spacing, const SmoothOptions& options) {
  if (path.size() < 3) return path;
  using namespace smoothing;  // the stages and their constants
  // Smoothed poses may let the pins drift as far as the solver's own steps did.
  double pin_tolerance = kPinSlack;
  rig::JointFrames frames;
  if (!options.pins.empty())
    for (const VecX& q : path) pin_tolerance = std::max(pin_tolerance, worst_pin_drift(skeleton, q, options.pins, frames));
  Smoother smoother(skeleton, body, options.margin, options.pins, pin_tolerance, options.certify_steps);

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

#include "solver/clip_smoothness.h"

#include <algorithm>
#include <cmath>

#include "rig/euler.h"

namespace untangle::solver {

std::vector<Quat> sample_clip(const rig::KeyedMotion& clip, double t) {
  const std::vector<double>& times = clip.times;
  if (t <= times.front()) return clip.rotation.front();
  if (t >= times.back()) return clip.rotation.back();
  const size_t i = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  if (clip.interpolation == rig::KeyInterpolation::kStep) return clip.rotation[i];
  const double u = (t - times[i]) / (times[i + 1] - times[i]);
  std::vector<Quat> out(clip.rotation[i].size());
  for (size_t j = 0; j < out.size(); ++j) out[j] = clip.rotation[i][j].slerp(u, clip.rotation[i + 1][j]).normalized();
  return out;
}

namespace {

// Samples either side of an instant that back_and_forth compares it with: half the window.
int back_and_forth_reach(double h) { return static_cast<int>(std::lround(0.5 * kBackAndForthWindow / h)); }

// The grid's samples at one phase: every kGridPhases-th of the finer instants, from `offset`.
struct Phase {
  const std::vector<std::vector<Vec3>>& v;  // per finer instant: every joint's velocity over one sample
  size_t offset;
  size_t size() const { return v.size() > offset ? (v.size() - offset + kGridPhases - 1) / kGridPhases : 0; }
  const Vec3& at(size_t i, size_t j) const { return v[offset + i * kGridPhases][j]; }
};

// The largest back_and_forth of joint j (clip_smoothness.h) over one phase, `reach` samples either side.
double back_and_forth_of(const Phase& v, size_t j, int reach) {
  double most = 0.0;
  const int n = static_cast<int>(v.size());
  for (int i = 1; i + 1 < n; ++i)
    for (int k = 1; k <= reach && i - k >= 0 && i + k < n; ++k) {
      const Vec3 in = v.at(i, j) - v.at(i - k, j), out = v.at(i + k, j) - v.at(i, j);
      const double back = -in.dot(out);
      if (back > 0.0) most = std::max(most, back / std::sqrt(std::max(in.squaredNorm(), out.squaredNorm())));
    }
  return most;
}

// The measure of one phase's velocities (joint j over sample i), samples h apart.
ClipSmoothness measure_phase(const Phase& v, double h, double floor) {
  ClipSmoothness out;
  if (v.size() < 2) return out;
  const int reach = back_and_forth_reach(h);
  for (size_t j = 0; j < v.v.front().size(); ++j) {
    Vec3 last_change = Vec3::Zero();  // the last velocity change above the floor
    for (size_t i = 1; i < v.size(); ++i) {
      const Vec3 change = v.at(i, j) - v.at(i - 1, j);
      // A key between two samples splits its turn over two changes: the corner spans both.
      if (i >= 2) out.sharpest_corner = std::max(out.sharpest_corner, (v.at(i, j) - v.at(i - 2, j)).norm());
      out.sharpest_corner = std::max(out.sharpest_corner, change.norm());
      if (change.norm() > floor) {
        const double smaller = std::min(last_change.norm(), change.norm()), larger = std::max(last_change.norm(), change.norm());
        if (last_change.dot(change) < 0.0 && smaller >= kJitterComparable * larger) ++out.jitter;
        last_change = change;
      }
    }
    out.back_and_forth = std::max(out.back_and_forth, back_and_forth_of(v, j, reach));
  }
  return out;
}

// The worst corner and back-and-forth of the grid's phases, the jitter of its own (clip_smoothness.h):
// velocities v over one sample h, taken at kGridPhases instants a sample.
ClipSmoothness measure_velocities(const std::vector<std::vector<Vec3>>& v, double h, double floor) {
  ClipSmoothness out;
  for (size_t phase = 0; phase < static_cast<size_t>(kGridPhases); ++phase) {
    const ClipSmoothness one = measure_phase(Phase{v, phase}, h, floor);
    out.sharpest_corner = std::max(out.sharpest_corner, one.sharpest_corner);
    if (phase == 0) out.jitter = one.jitter;
    out.back_and_forth = std::max(out.back_and_forth, one.back_and_forth);
  }
  return out;
}

std::vector<Vec3> velocities_between(const std::vector<Quat>& a, const std::vector<Quat>& b, double h) {
  std::vector<Vec3> v(a.size());
  for (size_t j = 0; j < a.size(); ++j) v[j] = rig::rotation_vector(a[j].conjugate() * b[j]) / h;  // in a's frame
  return v;
}

}  // namespace

SmoothnessGrid smoothness_grid(double ta, double tb) {
  SmoothnessGrid grid;
  grid.ta = ta;
  grid.pieces = std::max(1, static_cast<int>(std::ceil((tb - ta) * kSmoothnessRate)));
  if ((tb - ta) / grid.pieces > 0.0) grid.h = (tb - ta) / grid.pieces;
  return grid;
}

NearSmoothness::NearSmoothness(const SmoothnessGrid& grid, double t0, double t1, double floor)
    : grid_(grid), t0_(t0), t1_(t1), floor_(floor) {
  // Samples from two before t0 to two after t1, so that every velocity and change t0..t1 touches is
  // read; and twice back_and_forth's reach further, so is every comparison of velocities that
  // reaches one of them (from an instant up to the reach outside, as far again).
  const int margin = 2 + 2 * back_and_forth_reach(grid.h);
  first_ = std::max(-1, static_cast<int>(std::floor((t0 - grid.ta) / grid.h)) - margin);
  last_ = std::min(grid.pieces + 1, static_cast<int>(std::ceil((t1 - grid.ta) / grid.h)) + margin);
}

double NearSmoothness::instant(size_t i) const {
  return grid_.ta + (first_ + static_cast<double>(i) / kGridPhases) * grid_.h;
}

ClipSmoothness NearSmoothness::measure(const rig::KeyedMotion& motion) {
  if (motion.times.empty()) return {};
  at_.clear();
  for (size_t i = 0; i <= static_cast<size_t>((last_ - first_) * kGridPhases); ++i) at_.push_back(sample_clip(motion, instant(i)));
  velocity_.clear();
  for (size_t i = 0; i + kGridPhases < at_.size(); ++i)
    velocity_.push_back(velocities_between(at_[i], at_[i + kGridPhases], grid_.h));
  return measure_velocities(velocity_, grid_.h, floor_);
}

ClipSmoothness NearSmoothness::remeasure(const rig::KeyedMotion& motion) {
  if (at_.empty()) return measure(motion);
  // Keys strictly inside (t0, t1) change the motion there only: the instants outside, and the
  // velocities between two of them, are as measure() read them.
  std::vector<bool> moved(at_.size(), false);
  for (size_t i = 0; i < at_.size(); ++i) {
    const double t = instant(i);
    if (t > t0_ && t < t1_) {
      at_[i] = sample_clip(motion, t);
      moved[i] = true;
    }
  }
  for (size_t i = 0; i + kGridPhases < at_.size(); ++i)
    if (moved[i] || moved[i + kGridPhases]) velocity_[i] = velocities_between(at_[i], at_[i + kGridPhases], grid_.h);
  return measure_velocities(velocity_, grid_.h, floor_);
}

ClipSmoothness measure_smoothness(const rig::KeyedMotion& clip, double ta, double tb, double floor) {
  if (clip.times.empty() || !(tb >= ta)) return {};
  // Near the whole span, the window reaches the grid's ends: samples -1 to pieces + 1.
  return NearSmoothness(smoothness_grid(ta, tb), ta, tb, floor).measure(clip);
}

ClipSmoothness measure_smoothness_near(const rig::KeyedMotion& clip, const SmoothnessGrid& grid, double t0, double t1,
                                       double floor) {
  return NearSmoothness(grid, t0, t1, floor).measure(clip);
}

}  // namespace untangle::solver

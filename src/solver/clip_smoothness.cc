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

// One joint's velocities at one phase of the grid: every kGridPhases-th of the finer instants.
struct Phase {
  const Vec3* first;
  size_t size;
  const Vec3& operator[](size_t i) const { return first[i * kGridPhases]; }
};

// The squared sharpest corner of one phase: the largest change of velocity over one or two samples
// (a key between two samples splits its turn over two changes: the corner spans both).
double corner_squared(const Phase& v) {
  double most = 0.0;
  for (size_t i = 1; i < v.size; ++i) {
    if (i >= 2) most = std::max(most, (v[i] - v[i - 2]).squaredNorm());
    most = std::max(most, (v[i] - v[i - 1]).squaredNorm());
  }
  return most;
}

// The reversals of one phase's velocity changes above `floor` (clip_smoothness.h).
int jitter_of(const Phase& v, double floor) {
  int reversals = 0;
  Vec3 last_change = Vec3::Zero();  // the last velocity change above the floor
  for (size_t i = 1; i < v.size; ++i) {
    const Vec3 change = v[i] - v[i - 1];
    if (change.norm() > floor) {
      const double smaller = std::min(last_change.norm(), change.norm()), larger = std::max(last_change.norm(), change.norm());
      if (last_change.dot(change) < 0.0 && smaller >= kJitterComparable * larger) ++reversals;
      last_change = change;
    }
  }
  return reversals;
}

// The largest back_and_forth of one phase (clip_smoothness.h), `reach` samples either side.
double back_and_forth_of(const Phase& v, int reach) {
  double most = 0.0;
  const int n = static_cast<int>(v.size);
  for (int i = 1; i + 1 < n; ++i)
    for (int k = 1; k <= reach && i - k >= 0 && i + k < n; ++k) {
      const Vec3 in = v[i] - v[i - k], out = v[i + k] - v[i];
      const double back = -in.dot(out);
      if (back > 0.0) most = std::max(most, back / std::sqrt(std::max(in.squaredNorm(), out.squaredNorm())));
    }
  return most;
}

// Joint j's worst corner (squared) and back-and-forth over the grid's phases and the jitter of its
// own (clip_smoothness.h): v[i][j] is joint j's velocity over one sample h from the i-th of
// kGridPhases instants a sample. `joint` is scratch.
JointSmoothness measure_joint(const std::vector<std::vector<Vec3>>& v, size_t j, double h, double floor,
                              std::vector<Vec3>& joint) {
  JointSmoothness out;
  const int reach = back_and_forth_reach(h);
  joint.resize(v.size());  // one joint's velocities, contiguous
  for (size_t i = 0; i < v.size(); ++i) joint[i] = v[i][j];
  for (size_t phase = 0; phase < static_cast<size_t>(kGridPhases) && phase < v.size(); ++phase) {
    const Phase samples{joint.data() + phase, (v.size() - phase + kGridPhases - 1) / kGridPhases};
    if (samples.size < 2) continue;
    out.corner_squared = std::max(out.corner_squared, corner_squared(samples));
    if (phase == 0) out.jitter += jitter_of(samples, floor);
    out.back_and_forth = std::max(out.back_and_forth, back_and_forth_of(samples, reach));
  }
  return out;
}

ClipSmoothness combine(const std::vector<JointSmoothness>& joints) {
  ClipSmoothness out;
  double corner2 = 0.0;
  for (const JointSmoothness& s : joints) {
    corner2 = std::max(corner2, s.corner_squared);
    out.jitter += s.jitter;
    out.back_and_forth = std::max(out.back_and_forth, s.back_and_forth);
  }
  out.sharpest_corner = std::sqrt(corner2);
  return out;
}

// A joint's angular velocity from rotation a to b over h seconds, in a's frame.
Vec3 velocity_over(const Quat& a, const Quat& b, double h) { return rig::rotation_vector(a.conjugate() * b) / h; }

std::vector<Vec3> velocities_between(const std::vector<Quat>& a, const std::vector<Quat>& b, double h) {
  std::vector<Vec3> v(a.size());
  for (size_t j = 0; j < a.size(); ++j) v[j] = velocity_over(a[j], b[j], h);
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
  const size_t joints = at_.front().size();
  joints_.assign(joints, {});
  if (!velocity_.empty())
    for (size_t j = 0; j < joints; ++j) joints_[j] = measure_joint(velocity_, j, grid_.h, floor_, scratch_);
  return combine(joints_);
}

ClipSmoothness NearSmoothness::remeasure(const rig::KeyedMotion& motion) {
  if (at_.empty()) return measure(motion);
  // Keys strictly inside (t0, t1) change the motion there only: the instants outside, and the
  // velocities between two of them, are as measure() read them.
  // A move turns only some joints: a joint whose rotation at every instant sampled again is the
  // same to the bit keeps its velocities and its figures. Measuring smoothness is most of a
  // repair's time (85% of bench slerp 4's, by perf); there a remeasure finds 15 of 22 joints
  // turned on average, and the repair takes 4.0 s instead of 4.2 (the same clip to the byte).
  const size_t joints = at_.front().size();
  std::vector<char> moved(at_.size(), 0), changed(joints, 0);
  for (size_t i = 0; i < at_.size(); ++i) {
    const double t = instant(i);
    if (t > t0_ && t < t1_) {
      std::vector<Quat> now = sample_clip(motion, t);
      for (size_t j = 0; j < joints; ++j)
        if (now[j].coeffs() != at_[i][j].coeffs()) changed[j] = moved[i] = 1;
      at_[i].swap(now);
    }
  }
  for (size_t i = 0; i + kGridPhases < at_.size(); ++i) {
    if (!moved[i] && !moved[i + kGridPhases]) continue;
    for (size_t j = 0; j < joints; ++j)
      if (changed[j]) velocity_[i][j] = velocity_over(at_[i][j], at_[i + kGridPhases][j], grid_.h);
  }
  for (size_t j = 0; j < joints; ++j)
    if (changed[j]) joints_[j] = measure_joint(velocity_, j, grid_.h, floor_, scratch_);
  return combine(joints_);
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

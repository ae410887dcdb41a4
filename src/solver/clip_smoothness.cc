#include "solver/clip_smoothness.h"

#include <algorithm>
#include <cmath>

namespace untangle::solver {

namespace {

// The rotation from a to b as a rotation vector in a's frame (radians), the short way round.
Vec3 turn_between(const Quat& a, const Quat& b) {
  Quat d = a.conjugate() * b;
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();  // the short way round
  const Eigen::AngleAxisd turn(d.normalized());
  return turn.angle() * turn.axis();
}

}  // namespace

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

// The measure over the grid's samples first..last (indices from -1 to pieces + 1).
// Samples either side of an instant that back_and_forth compares it with: half the window.
int back_and_forth_reach(double h) { return static_cast<int>(std::lround(0.5 * kBackAndForthWindow / h)); }

// The largest back_and_forth of one joint's velocities v (clip_smoothness.h), `reach` samples either side.
double back_and_forth_of(const std::vector<Vec3>& v, int reach) {
  double most2 = 0.0;  // squared
  const int n = static_cast<int>(v.size());
  for (int i = 1; i + 1 < n; ++i)
    for (int k = 1; k <= reach && i - k >= 0 && i + k < n; ++k) {
      const Vec3 in = v[i] - v[i - k], out = v[i + k] - v[i];
      if (in.dot(out) < 0.0) most2 = std::max(most2, std::min(in.squaredNorm(), out.squaredNorm()));
    }
  return std::sqrt(most2);
}

ClipSmoothness measure_samples(const rig::KeyedMotion& clip, const SmoothnessGrid& grid, int first, int last,
                               double floor) {
  ClipSmoothness out;
  std::vector<std::vector<Quat>> at;
  for (int i = first; i <= last; ++i) at.push_back(sample_clip(clip, grid.ta + i * grid.h));
  if (at.size() < 3) return out;
  const double h = grid.h;
  const size_t joints = at.front().size();
  const int reach = back_and_forth_reach(h);
  std::vector<Vec3> velocities;
  for (size_t j = 0; j < joints; ++j) {
    Vec3 last_change = Vec3::Zero();  // the last velocity change above the floor
    Vec3 before_previous = Vec3::Zero(), previous = turn_between(at[0][j], at[1][j]) / h;
    velocities.assign(1, previous);
    for (size_t i = 1; i + 1 < at.size(); ++i) {
      const Vec3 velocity = turn_between(at[i][j], at[i + 1][j]) / h;
      velocities.push_back(velocity);
      const Vec3 change = velocity - previous;
      // A key between two samples splits its turn over two changes: the corner spans both.
      if (i >= 2) out.sharpest_corner = std::max(out.sharpest_corner, (velocity - before_previous).norm());
      out.sharpest_corner = std::max(out.sharpest_corner, change.norm());
      if (change.norm() > floor) {
        const double smaller = std::min(last_change.norm(), change.norm()), larger = std::max(last_change.norm(), change.norm());
        if (last_change.dot(change) < 0.0 && smaller >= kJitterComparable * larger) ++out.jitter;
        last_change = change;
      }
      before_previous = previous;
      previous = velocity;
    }
    out.back_and_forth = std::max(out.back_and_forth, back_and_forth_of(velocities, reach));
  }
  return out;
}

}  // namespace

SmoothnessGrid smoothness_grid(double ta, double tb) {
  SmoothnessGrid grid;
  grid.ta = ta;
  grid.pieces = std::max(1, static_cast<int>(std::ceil((tb - ta) * kSmoothnessRate)));
  if ((tb - ta) / grid.pieces > 0.0) grid.h = (tb - ta) / grid.pieces;
  return grid;
}

ClipSmoothness measure_smoothness(const rig::KeyedMotion& clip, double ta, double tb, double floor) {
  if (clip.times.empty() || !(tb >= ta)) return {};
  const SmoothnessGrid grid = smoothness_grid(ta, tb);
  return measure_samples(clip, grid, -1, grid.pieces + 1, floor);
}

ClipSmoothness measure_smoothness_near(const rig::KeyedMotion& clip, const SmoothnessGrid& grid, double t0, double t1,
                                       double floor) {
  if (clip.times.empty()) return {};
  // Samples from two before t0 to two after t1, so that every velocity and change t0..t1 touches is
  // read; and twice back_and_forth's reach further, so is every comparison of velocities that
  // reaches one of them (from an instant up to the reach outside, as far again).
  const int margin = 2 + 2 * back_and_forth_reach(grid.h);
  const int first = std::max(-1, static_cast<int>(std::floor((t0 - grid.ta) / grid.h)) - margin);
  const int last = std::min(grid.pieces + 1, static_cast<int>(std::ceil((t1 - grid.ta) / grid.h)) + margin);
  return measure_samples(clip, grid, first, last, floor);
}

}  // namespace untangle::solver

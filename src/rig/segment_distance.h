#pragma once
// Closest points between two line segments: the distance between two capsule axes.
#include <algorithm>

#include "core/types.h"

namespace untangle::rig {

struct ClosestPoints {
  double s = 0.0;  // parameter on segment 1 (p1 + s (q1 - p1)), in [0, 1]
  double t = 0.0;  // parameter on segment 2
  Vec3 on1, on2;   // the two closest points
  double distance = 0.0;
};

// Segments [p1, q1] and [p2, q2]; handles degenerate (point) and parallel segments.
ClosestPoints closest_points(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2);

// Axes with a squared length at most this are points (closest_parameters, and pair_lanes.h's
// four-at-once copy of it).
constexpr double kTinyLength2 = 1e-14;

// The kernel of closest_points on segments given as start p, axis d and a = |d|^2 (the energy's
// hot loop precomputes these once per segment). Sets s, t and separation = on1 - on2.
// Minimises |p1 + s d1 - p2 - t d2|^2 over the unit square: solve the unconstrained 2x2 system,
// clamp s, recompute the best t for that s, clamp it, and recompute s for that t. For convex
// quadratics on a box this two-pass clamp finds the minimiser.
// The common case (neither segment a point) has no data-dependent branch: whether t needs its
// clamp is a coin toss per pair, and a mispredicted branch costs more than the division the
// select wastes. (b * 0 - c) and (b * 1 - c) are exactly -c and b - c, so the bits are those of
// the branching form.
inline void closest_parameters(const Vec3& p1, const Vec3& d1, double a, const Vec3& p2, const Vec3& d2, double e,
                               double& s, double& t, Vec3& separation) {
  constexpr double kTiny = kTinyLength2;  // short name for the tests below
  const Vec3 r = p1 - p2;
  const double f = d2.dot(r);
  s = 0.0;
  t = 0.0;
  if (a <= kTiny && e <= kTiny) {
    // both points
  } else if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // >= 0; 0 when parallel
      s = denom > kTiny * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      const double t_free = (b * s + f) / e;
      t = std::clamp(t_free, 0.0, 1.0);
      const double s_clamped = std::clamp((b * t - c) / a, 0.0, 1.0);
      s = t == t_free ? s : s_clamped;
    }
  }
  separation = r + s * d1 - t * d2;
}

}  // namespace untangle::rig

#include "rig/segment_distance.h"

#include <algorithm>
#include <cmath>

namespace untangle::rig {

namespace {
constexpr double kTiny = 1e-14;
double clamp01(double v) { return std::min(1.0, std::max(0.0, v)); }
}  // namespace

ClosestPoints closest_points(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  // Minimise |p1 + s d1 - p2 - t d2|^2 over the unit square: solve the unconstrained 2x2 system,
  // clamp s, recompute the best t for that s, clamp it, and recompute s for that t. For convex
  // quadratics on a box this two-pass clamp finds the minimiser.
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= kTiny && e <= kTiny) {
    // both points
  } else if (a <= kTiny) {
    t = clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = clamp01(-c / a);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // >= 0; 0 when parallel
      s = denom > kTiny * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = clamp01(-c / a);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((b - c) / a);
      }
    }
  }
  ClosestPoints out;
  out.s = s;
  out.t = t;
  out.on1 = p1 + s * d1;
  out.on2 = p2 + t * d2;
  out.distance = (out.on1 - out.on2).norm();
  return out;
}

}  // namespace untangle::rig

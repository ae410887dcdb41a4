#pragma once
// Closest points between two line segments: the distance between two capsule axes.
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

}  // namespace untangle::rig

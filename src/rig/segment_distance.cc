#include "rig/segment_distance.h"

namespace untangle::rig {

ClosestPoints closest_points(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2;
  ClosestPoints out;
  Vec3 separation;
  closest_parameters(p1, d1, d1.squaredNorm(), p2, d2, d2.squaredNorm(), out.s, out.t, separation);
  out.on1 = p1 + out.s * d1;
  out.on2 = p2 + out.t * d2;
  out.distance = separation.norm();
  return out;
}

}  // namespace untangle::rig

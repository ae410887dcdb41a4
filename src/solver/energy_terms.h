#pragma once
// RepulsiveEnergy's per-pair kernel, shared by energy.cc and broad_phase.cc and inlined into
// their loops (a call per pair costs more than the arithmetic it would save to keep apart).
#include <limits>

#include "rig/segment_distance.h"
#include "solver/energy.h"

namespace untangle::solver {

// Closest points of pair p's axes at the given placed segments: s on the first, separation
// between them; returns the pair's clearance (distance - both radii) and sets distance.
inline double pair_geometry(const Vec3* start, const Vec3* axis, const double* length2, int a, int b,
                            double radius_a, double radius_b, double& s, Vec3& separation, double& distance) {
  double t;
  rig::closest_parameters(start[a], axis[a], length2[a], start[b], axis[b], length2[b], s, t, separation);
  distance = separation.norm();
  return distance - radius_a - radius_b;
}

inline void RepulsiveEnergy::pair_term(int i, bool with_gradient, Term& term) const {
  const PairData& p = pairs_[i];
  double s, distance;
  Vec3 separation;
  const double d = pair_geometry(start_.data(), axis_.data(), length2_.data(), p.a, p.b, p.radius_a, p.radius_b, s,
                                 separation, distance);
  term.clearance = d;
  if (with_gradient && d > 0.0 && distance > 0.0) {
    // dE/dD = -1/D^2 along the unit separation on the first closest point, opposite on the
    // second. The second point is on1 - separation and separation x g = 0, so both torques
    // about the origin are on1 x g.
    term.force = (-1.0 / (d * d * distance)) * separation;
    const Vec3 on1 = start_[p.a] + s * axis_[p.a];
    term.moment = on1.cross(term.force);
  } else {
    term.force.setZero();
    term.moment.setZero();
  }
}

inline void RepulsiveEnergy::note_clearance(int i, double d, Sums& sums) const {
  if (sums.clearances) (*sums.clearances)[i] = d;
  if (d < sums.sample.min_clearance) {
    sums.sample.min_clearance = d;
    sums.sample.closest_pair = i;
  }
}

inline void RepulsiveEnergy::add_term(int i, const Term& term, double sign, Sums& sums) const {
  if (term.clearance <= 0.0) {
    sums.sample.energy = std::numeric_limits<double>::infinity();
    return;
  }
  if (sign > 0.0) sums.sample.energy += 1.0 / term.clearance;
  else sums.sample.energy -= 1.0 / term.clearance;
  if (!sums.with_gradient) return;
  const PairData& p = pairs_[i];
  if (sign > 0.0) {
    force_[p.joint_a] += term.force;
    torque_[p.joint_a] += term.moment;
    force_[p.joint_b] -= term.force;
    torque_[p.joint_b] -= term.moment;
  } else {
    force_[p.joint_a] -= term.force;
    torque_[p.joint_a] -= term.moment;
    force_[p.joint_b] += term.force;
    torque_[p.joint_b] += term.moment;
  }
}

}  // namespace untangle::solver

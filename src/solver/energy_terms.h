#pragma once
// RepulsiveEnergy's per-pair term, shared by energy.cc and broad_phase.cc and inlined into their
// loops (a call per pair costs more than the arithmetic it would save to keep apart).
#include <limits>

#include "solver/energy.h"

namespace untangle::solver {

inline void RepulsiveEnergy::term_of(int k, bool with_gradient, Term& term) const {
  const GeometryLanes& g = geometry_lanes_;
  const double d = g.clearance[k], distance = g.distance[k];
  term.clearance = d;
  if (with_gradient && d > 0.0 && distance > 0.0) {
    // dE/dD = -1/D^2 along the unit separation on the first closest point, opposite on the
    // second. The second point is on1 - separation and separation x g = 0, so both torques
    // about the origin are on1 x g.
    term.force = (-1.0 / (d * d * distance)) * Vec3(g.sx[k], g.sy[k], g.sz[k]);
    term.moment = Vec3(g.ox[k], g.oy[k], g.oz[k]).cross(term.force);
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
  const int ja = pairs_.joint_a[i], jb = pairs_.joint_b[i];
  if (sign > 0.0) {
    force_[ja] += term.force;
    torque_[ja] += term.moment;
    force_[jb] -= term.force;
    torque_[jb] -= term.moment;
  } else {
    force_[ja] -= term.force;
    torque_[ja] -= term.moment;
    force_[jb] += term.force;
    torque_[jb] += term.moment;
  }
}

}  // namespace untangle::solver

// RepulsiveEnergy's broad phase (energy.h): snapshots of the far pairs and their reuse.
#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/energy_terms.h"

namespace untangle::solver {

void RepulsiveEnergy::take_snapshot(Sums& sums) const {
  ++snapshots_;
  reuses_ = 0;
  snapshot_stale_ = false;
  const int n = skeleton_.joint_count();
  const int pairs = pairs_.size();
  snap_terms_.resize(pairs);
  near_.clear();
  far_.clear();
  far_force_.assign(n, Vec3::Zero());
  far_torque_.assign(n, Vec3::Zero());
  far_energy_ = 0.0;
  far_least_ = std::numeric_limits<double>::infinity();
  far_least_pair_ = -1;
  // Forces of every pair are kept even when the caller wants none: a far pair that later moves
  // past its bound is taken out of the sums with them.
  pair_geometry_of(nullptr, pairs);
  for (int i = 0; i < pairs; ++i) {
    Term& term = snap_terms_[i];
    term_of(i, true, term);
    note_clearance(i, term.clearance, sums);
    if (term.clearance >= broad_.far_clearance) {
      far_.push_back(i);
      far_energy_ += 1.0 / term.clearance;
      far_force_[pairs_.joint_a[i]] += term.force;
      far_torque_[pairs_.joint_a[i]] += term.moment;
      far_force_[pairs_.joint_b[i]] -= term.force;
      far_torque_[pairs_.joint_b[i]] -= term.moment;
      if (term.clearance < far_least_) {
        far_least_ = term.clearance;
        far_least_pair_ = i;
      }
    } else {
      near_.push_back(i);
    }
    add_term(i, term, 1.0, sums);
  }
  const size_t segments = body_.segments.size();
  snap_start_.resize(segments);
  snap_end_.resize(segments);
  for (size_t s = 0; s < segments; ++s) {
    snap_start_[s] = segment_lanes_.start(static_cast<int>(s));
    snap_end_[s] = snap_start_[s] + segment_lanes_.axis(static_cast<int>(s));
  }
}

void RepulsiveEnergy::reuse_snapshot(Sums& sums) const {
  // How far each segment's axis has moved since the snapshot (its farthest end bounds every point).
  const size_t segments = body_.segments.size();
  moved_.resize(segments);
  double most = 0.0;
  for (size_t s = 0; s < segments; ++s) {
    const Vec3 start = segment_lanes_.start(static_cast<int>(s));
    const double m0 = (start - snap_start_[s]).norm();
    const double m1 = (start + segment_lanes_.axis(static_cast<int>(s)) - snap_end_[s]).norm();
    moved_[s] = std::max(m0, m1);
    most = std::max(most, moved_[s]);
  }
  // Every far pair within its bound when even the two farthest-moved segments would be; otherwise
  // the far pairs past theirs, in far_'s order.
  const bool all_within = 2.0 * most <= broad_.epsilon * far_least_;
  past_.clear();
  if (!all_within) {
    for (int i : far_)
      if (moved_[pairs_.a[i]] + moved_[pairs_.b[i]] > broad_.epsilon * snap_terms_[i].clearance) past_.push_back(i);
    if (static_cast<double>(past_.size()) > broad_.refresh_fraction * static_cast<double>(far_.size())) {
      if (reuses_ < kMinReuses) {
        // The motion outruns the bounds: snapshots would cost more than they save for a while.
        ++snapshots_;  // exact values from here on: a new basis to compare within
        exact_left_ = kBackOff;
        exact_pairs(sums);
        return;
      }
      take_snapshot(sums);
      return;
    }
  }
  ++reuses_;
  exact_pairs(sums, &near_);
  Term term;
  sums.sample.energy += far_energy_;
  if (sums.with_gradient)
    for (int j = 0; j < skeleton_.joint_count(); ++j) {
      force_[j] += far_force_[j];
      torque_[j] += far_torque_[j];
    }
  if (all_within && !sums.clearances) {
    // The least far clearance moved by at most 2 * most: a lower bound for all of them.
    note_clearance(far_least_pair_, far_least_ - 2.0 * most, sums);
    return;
  }
  // The far pairs past their bound, their geometry all at once (the near pairs' is used up).
  pair_geometry_of(past_.data(), static_cast<int>(past_.size()));
  size_t next_past = 0;
  for (int i : far_) {
    if (next_past == past_.size() || past_[next_past] != i) {
      note_clearance(i, snap_terms_[i].clearance - moved_[pairs_.a[i]] - moved_[pairs_.b[i]], sums);
      continue;
    }
    // Past its bound: its snapshot term leaves the sums and its exact term enters.
    add_term(i, snap_terms_[i], -1.0, sums);
    term_of(static_cast<int>(next_past++), sums.with_gradient, term);
    note_clearance(i, term.clearance, sums);
    add_term(i, term, 1.0, sums);
  }
}

}  // namespace untangle::solver

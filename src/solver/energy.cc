#include "solver/energy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/energy_terms.h"
#include "solver/pair_lanes.h"

namespace untangle::solver {

BroadPhase unfold_broad_phase(const BroadPhase& asked, const rig::Body& body) {
  BroadPhase used = asked;
  used.enabled = asked.enabled || (asked.auto_from_pairs > 0 && static_cast<int>(body.pairs.size()) >= asked.auto_from_pairs);
  return used;
}

RepulsiveEnergy::RepulsiveEnergy(const rig::Skeleton& skeleton, const rig::Body& body, BroadPhase broad_phase)
    : skeleton_(skeleton), body_(body), broad_(broad_phase) {
  for (const rig::SegmentPair& p : body.pairs) {
    const rig::Segment& sa = body.segments[p.a];
    const rig::Segment& sb = body.segments[p.b];
    pairs_.a.push_back(p.a);
    pairs_.b.push_back(p.b);
    pairs_.joint_a.push_back(sa.joint);
    pairs_.joint_b.push_back(sb.joint);
    pairs_.radius_a.push_back(sa.radius);
    pairs_.radius_b.push_back(sb.radius);
  }
  for (int k = 3; k < skeleton.coordinate_count(); ++k)
    if (skeleton.is_free(k)) free_coordinates_.push_back(k);
}

EnergySample RepulsiveEnergy::evaluate(const VecX& q, std::vector<double>* clearances) const {
  return accumulate(q, false, clearances);
}

EnergySample RepulsiveEnergy::evaluate_with_gradient(const VecX& q, VecX& gradient,
                                                     std::vector<double>* clearances) const {
  EnergySample sample = accumulate(q, true, clearances);
  const int n = skeleton_.joint_count();
  gradient.setZero(skeleton_.coordinate_count());
  if (!std::isfinite(sample.energy)) return sample;
  // Sum forces and torques of every subtree into its root (children come after parents).
  for (int j = n - 1; j > 0; --j) {
    const int p = skeleton_.joint(j).parent;
    force_[p] += force_[j];
    torque_[p] += torque_[j];
  }
  // Only coordinates that move get a component (the root and locked axes stay 0).
  int last_joint = -1;
  Vec3 moment = Vec3::Zero();
  for (int k : free_coordinates_) {
    const int j = k / 3;
    if (j != last_joint) {
      moment = torque_[j] - frames_.position[j].cross(force_[j]);
      last_joint = j;
    }
    gradient[k] = frames_.axes[j].col(k % 3).dot(moment);
  }
  return sample;
}

void RepulsiveEnergy::place_segments(const VecX& q) const {
  rig::forward_kinematics(skeleton_, q, frames_);
  segments_from_frames(nullptr);  // segment axes once per evaluation, not once per pair
}

void RepulsiveEnergy::exact_pairs(Sums& sums, const std::vector<int>* only) const {
  const int* list = only ? only->data() : nullptr;
  const int count = only ? static_cast<int>(only->size()) : pairs_.size();
  pair_geometry_of(list, count);
  if (sums.with_gradient) exact_loop<true>(sums, list, count);
  else exact_loop<false>(sums, list, count);
}

void RepulsiveEnergy::pair_geometry_of(const int* only, int count) const {
  GeometryLanes& g = geometry_lanes_;
  for (std::vector<double>* v : {&g.clearance, &g.ox, &g.oy, &g.oz, &g.sx, &g.sy, &g.sz, &g.distance})
    v->resize(pairs_.size());
  const SegmentLanes& l = segment_lanes_;
  const PairLists& p = pairs_;
  lanes::pair_geometry({l.x.data(), l.y.data(), l.z.data(), l.ax.data(), l.ay.data(), l.az.data(), l.length2.data()},
                       {p.a.data(), p.b.data(), p.radius_a.data(), p.radius_b.data()}, only, count,
                       {g.clearance.data(), g.ox.data(), g.oy.data(), g.oz.data(), g.sx.data(), g.sy.data(),
                        g.sz.data(), g.distance.data()});
}

// The hot loop of the exact energy, written out (no Term in between), over the pairs' geometry that
// pair_geometry_of has just put in geometry_lanes_ (by listed index; bit for bit pair_geometry's).
template <bool kGradient>
void RepulsiveEnergy::exact_loop(Sums& sums, const int* only, int count) const {
  double* const clearances = sums.clearances ? sums.clearances->data() : nullptr;
  // Raw pointers: the force stores below would otherwise make the compiler reload each vector's
  // data pointer for every pair.
  const int* const joint_a = pairs_.joint_a.data();
  const int* const joint_b = pairs_.joint_b.data();
  const GeometryLanes& g = geometry_lanes_;
  Vec3* const force = force_.data();
  Vec3* const torque = torque_.data();
  EnergySample& sample = sums.sample;
  for (int k = 0; k < count; ++k) {
    const int i = only ? only[k] : k;
    const double d = g.clearance[k], distance = g.distance[k];
    const Vec3 separation(g.sx[k], g.sy[k], g.sz[k]);
    if (clearances) clearances[i] = d;
    if (d < sample.min_clearance) {
      sample.min_clearance = d;
      sample.closest_pair = i;
    }
    if (d <= 0.0) {
      sample.energy = std::numeric_limits<double>::infinity();
      continue;
    }
    sample.energy += 1.0 / d;
    if (kGradient && distance > 0.0) {
      // As term_of (energy_terms.h).
      const Vec3 push = (-1.0 / (d * d * distance)) * separation;
      const Vec3 moment = Vec3(g.ox[k], g.oy[k], g.oz[k]).cross(push);
      force[joint_a[i]] += push;
      torque[joint_a[i]] += moment;
      force[joint_b[i]] -= push;
      torque[joint_b[i]] -= moment;
    }
  }
}

EnergySample RepulsiveEnergy::clearances_of(const VecX& q, const std::vector<int>& pairs,
                                            std::vector<double>& clearances) const {
  place_segments_of(q, pairs);
  return listed_clearances(pairs, clearances);
}

EnergySample RepulsiveEnergy::clearances_of_rotations(const std::vector<Quat>& local, const std::vector<int>& pairs,
                                                      std::vector<double>& clearances) const {
  mark_needed(pairs);
  rig::frames_from_rotations(skeleton_, local, &needed_joints_, frames_);
  segments_from_frames(&needed_segments_);
  return listed_clearances(pairs, clearances);
}

EnergySample RepulsiveEnergy::evaluate_rotations(const std::vector<Quat>& local, std::vector<double>* clearances) const {
  rig::frames_from_rotations(skeleton_, local, nullptr, frames_);
  segments_from_frames(nullptr);
  if (clearances) clearances->resize(body_.pairs.size());
  Sums sums;
  sums.sample.min_clearance = std::numeric_limits<double>::infinity();
  sums.clearances = clearances;
  exact_pairs(sums);
  return sums.sample;
}

EnergySample RepulsiveEnergy::listed_clearances(const std::vector<int>& pairs, std::vector<double>& clearances) const {
  clearances.resize(body_.pairs.size());
  Sums sums;
  sums.sample.min_clearance = std::numeric_limits<double>::infinity();
  sums.clearances = &clearances;
  pair_geometry_of(pairs.data(), static_cast<int>(pairs.size()));
  for (size_t k = 0; k < pairs.size(); ++k) note_clearance(pairs[k], geometry_lanes_.clearance[k], sums);
  return sums.sample;
}

// The joints and segments of the listed pairs only: a segment needs its joint's frame and its
// child's position, and each of those its ancestors' frames (joints come after their parents).
void RepulsiveEnergy::mark_needed(const std::vector<int>& pairs) const {
  const int n = skeleton_.joint_count();
  needed_joints_.assign(n, 0);
  needed_segments_.assign(body_.segments.size(), 0);
  for (int p : pairs)
    for (int s : {pairs_.a[p], pairs_.b[p]}) {
      needed_segments_[s] = 1;
      const rig::Segment& segment = body_.segments[s];
      needed_joints_[segment.joint] = 1;
      if (segment.child >= 0) needed_joints_[segment.child] = 1;
    }
  for (int j = n - 1; j > 0; --j)
    if (needed_joints_[j] && skeleton_.joint(j).parent >= 0) needed_joints_[skeleton_.joint(j).parent] = 1;
}

void RepulsiveEnergy::place_segments_of(const VecX& q, const std::vector<int>& pairs) const {
  mark_needed(pairs);
  rig::forward_kinematics_of(skeleton_, q, needed_joints_, frames_);
  segments_from_frames(&needed_segments_);
}

void RepulsiveEnergy::segments_from_frames(const std::vector<char>* needed) const {
  const size_t segments = body_.segments.size();
  SegmentLanes& l = segment_lanes_;
  for (std::vector<double>* v : {&l.x, &l.y, &l.z, &l.ax, &l.ay, &l.az, &l.length2}) v->resize(segments);
  for (size_t i = 0; i < segments; ++i) {
    if (needed && !(*needed)[i]) continue;
    const Vec3 start = rig::segment_start(frames_, body_.segments[i]);
    const Vec3 axis = rig::segment_end(frames_, body_.segments[i]) - start;
    l.x[i] = start.x();
    l.y[i] = start.y();
    l.z[i] = start.z();
    l.ax[i] = axis.x();
    l.ay[i] = axis.y();
    l.az[i] = axis.z();
    l.length2[i] = axis.squaredNorm();
  }
}

EnergySample RepulsiveEnergy::accumulate(const VecX& q, bool with_gradient,
                                         std::vector<double>* clearances) const {
  place_segments(q);
  const int n = skeleton_.joint_count();
  if (with_gradient) {
    force_.assign(n, Vec3::Zero());
    torque_.assign(n, Vec3::Zero());
  }
  if (clearances) clearances->resize(body_.pairs.size());
  Sums sums;
  sums.sample.min_clearance = std::numeric_limits<double>::infinity();
  sums.with_gradient = with_gradient;
  sums.clearances = clearances;
  if (!broad_.enabled) {
    exact_pairs(sums);
  } else if (exact_left_ > 0) {
    --exact_left_;
    exact_pairs(sums);
    if (exact_left_ == 0) snapshot_stale_ = true;
  } else if (snapshots_ == 0 || snapshot_stale_) {
    take_snapshot(sums);
  } else {
    reuse_snapshot(sums);
  }
  return sums.sample;
}

}  // namespace untangle::solver

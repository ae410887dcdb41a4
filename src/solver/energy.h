#pragma once
// The repulsive energy of eq. 1, G(q) = sum over pairs of 1 / D, where D is a pair's clearance
// (capsule-axis distance minus both radii), and its analytic gradient with respect to q.
//
// Gradient: by the envelope theorem the closest points may be treated as material points of their
// segments, so each pair pushes its two closest points with -dE/dD along their separation. Forces
// and torques are summed up the tree (children into parents); coordinate k of joint j with world
// axis w at the joint origin o then has dG/dq_k = w . (T_j - o x F_j), where F_j, T_j are the force
// and torque (about the world origin) on the subtree of j. Cost: O(#pairs + #joints).
//
// Broad phase (optional, BroadPhase::enabled): far pairs are evaluated exactly only now and then.
// At a snapshot (a full exact evaluation) every pair with clearance c >= far_clearance becomes
// "far"; its 1/c and its force are summed once. Later, a segment whose axis ends have moved by m
// (world, since the snapshot) carries every point of its axis at most m from where it was, so a far
// pair's clearance D satisfies |D - c| <= m_a + m_b. While m_a + m_b <= epsilon * c the pair is
// reused: its energy term 1/c is within epsilon / (1 - epsilon) of the true 1/D (relative), its
// gradient term is the snapshot's, and its reported clearance is the valid LOWER bound
// c - m_a - m_b (so certification stays sound). A far pair past that bound is evaluated exactly;
// when more than refresh_fraction of the far pairs are past it, the evaluation takes a new snapshot.
// Near pairs are always exact. The energy is then a function of the pose and the snapshot: callers
// that compare energies (Unfolder) compare only values of one snapshot (snapshots()).
// When the motion outruns the bounds (a snapshot reused fewer than kMinReuses times), the next
// kBackOff evaluations are plain exact ones: then the broad phase costs no more than the exact path.
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"
#include "rig/skeleton.h"

namespace untangle::solver {

struct EnergySample {
  double energy = 0.0;         // +inf when a pair touches or overlaps
  double min_clearance = 0.0;  // metres (a lower bound for far pairs under the broad phase)
  int closest_pair = -1;       // index into Body::pairs
};

// Bodies from this many pairs up unfold with the broad phase unless told otherwise.
constexpr int kBroadPhaseAutoPairs = 500;

struct BroadPhase {
  bool enabled = false;         // false: every pair exact at every evaluation
  double far_clearance = 0.15;  // metres: pairs at least this clear at a snapshot are far
  double epsilon = 0.1;         // reuse a far pair while its clearance may have changed by <= epsilon of it
  double refresh_fraction = 0.1;   // a new snapshot once more far pairs than this fraction are past the bound
  // Unfold turns it on by itself for a body with at least this many pairs (0: never; see
  // unfold_broad_phase).
  int auto_from_pairs = kBroadPhaseAutoPairs;
};

// What an unfold walk evaluates with: `asked`, switched on when the body has auto_from_pairs pairs
// or more. On the 65-joint character with fingers (1155 pairs) the 11 bench unfolds took a median
// 2.5 ms with it against 3.4 ms without (untangle-bench, README "Scaling", 2026-12-25). Interpolation
// does not switch it on: there its look-ahead is refused more often against snapshot energies
// (3,356 steps against 2,244) and the same pairs took 8.3 ms against 6.0. On the 177-pair benchmark
// rig it would change paths for little gain.
BroadPhase unfold_broad_phase(const BroadPhase& asked, const rig::Body& body);

// A snapshot reused fewer times than this before it needs renewing did not pay for itself...
constexpr int kMinReuses = 4;
// ... and then this many evaluations go exact before the next snapshot is tried.
constexpr int kBackOff = 8;

// Evaluates G and its gradient. Holds scratch buffers (and the broad phase's snapshot): one
// instance per thread, and per walk when the broad phase is on.
class RepulsiveEnergy {
 public:
  RepulsiveEnergy(const rig::Skeleton& skeleton, const rig::Body& body, BroadPhase broad_phase = {});

  // q  #coordinates pose. Fills clearances (#pairs) when given.
  EnergySample evaluate(const VecX& q, std::vector<double>* clearances = nullptr) const;
  // As evaluate, plus gradient  #coordinates dG/dq (zero on coordinates that never move).
  EnergySample evaluate_with_gradient(const VecX& q, VecX& gradient,
                                      std::vector<double>* clearances = nullptr) const;

  // Clearances of the listed pairs only (#pairs entries; the others keep their values), for
  // checks that have already ruled the rest out. Returns the smallest of them and its pair;
  // energy is left 0 (a partial sum means nothing). Always exact.
  EnergySample clearances_of(const VecX& q, const std::vector<int>& pairs, std::vector<double>& clearances) const;
  // As evaluate (without gradient, always exact) and clearances_of, posed by each joint's local
  // rotation (#joints, rig::frames_from_rotations) instead of coordinates: for checks of keyed
  // motions, whose instants are slerped quaternions.
  EnergySample evaluate_rotations(const std::vector<Quat>& local, std::vector<double>* clearances = nullptr) const;
  EnergySample clearances_of_rotations(const std::vector<Quat>& local, const std::vector<int>& pairs,
                                       std::vector<double>& clearances) const;

  // Frames of the last evaluate or evaluate_with_gradient (valid until the next call; clearances_of
  // places only the joints its pairs need).
  const rig::JointFrames& frames() const { return frames_; }
  const rig::Skeleton& skeleton() const { return skeleton_; }
  const rig::Body& body() const { return body_; }
  // How many times the broad phase changed what far pairs contribute: a new snapshot, or a switch
  // to exact evaluations (energies of one count compare; 0 when off).
  int snapshots() const { return snapshots_; }
  // Far pairs of the current snapshot (0 when the broad phase is off).
  int far_pairs() const { return static_cast<int>(far_.size()); }

 private:
  // One pair's term at the placed segments.
  struct Term {
    double clearance = 0.0;
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();  // on the first segment's joint (the second gets minus)
  };
  // Running sums of one evaluation.
  struct Sums {
    EnergySample sample;
    bool with_gradient = false;
    std::vector<double>* clearances = nullptr;
  };

  EnergySample accumulate(const VecX& q, bool with_gradient, std::vector<double>* clearances) const;
  void place_segments(const VecX& q) const;  // FK, then each segment's start and axis
  void place_segments_of(const VecX& q, const std::vector<int>& pairs) const;  // only what `pairs` need
  void mark_needed(const std::vector<int>& pairs) const;  // needed_joints_ and needed_segments_ of `pairs`
  // Each segment's start and axis from frames_ (only the marked ones when `needed` is given).
  void segments_from_frames(const std::vector<char>* needed) const;
  EnergySample listed_clearances(const std::vector<int>& pairs, std::vector<double>& clearances) const;
  // A pair's term from its geometry at geometry_lanes_[k] (pair_geometry_of): its clearance and,
  // when with_gradient, its force and moment; forces only when clear.
  void term_of(int k, bool with_gradient, Term& term) const;
  void add_term(int i, const Term& term, double sign, Sums& sums) const;  // into energy, force_, torque_
  void note_clearance(int i, double d, Sums& sums) const;
  // The listed pairs (all when `only` is null), exactly.
  void exact_pairs(Sums& sums, const std::vector<int>* only = nullptr) const;
  template <bool kGradient>
  void exact_loop(Sums& sums, const int* only, int count) const;
  // The listed pairs' closest points, into geometry_lanes_ (pair_lanes.h: four at a time where it can).
  void pair_geometry_of(const int* only, int count) const;
  // Broad phase: a full exact evaluation that becomes the new snapshot, or the reuse of the last.
  void take_snapshot(Sums& sums) const;
  void reuse_snapshot(Sums& sums) const;

  const rig::Skeleton& skeleton_;
  const rig::Body& body_;
  const BroadPhase broad_;
  // Per pair, as plain arrays (pair_lanes.h reads them): its segments, their radii, and the joints
  // that carry them.
  struct PairLists {
    std::vector<int> a, b, joint_a, joint_b;
    std::vector<double> radius_a, radius_b;
    int size() const { return static_cast<int>(a.size()); }
  };
  PairLists pairs_;
  std::vector<int> free_coordinates_;  // coordinates the gradient fills
  mutable rig::JointFrames frames_;
  mutable std::vector<char> needed_joints_, needed_segments_;  // scratch of place_segments_of
  mutable std::vector<Vec3> force_, torque_;
  // Per segment, of the last evaluation: its axis start, its axis and the axis' squared length,
  // as plain arrays for pair_lanes.h. The one copy: the gradient and the broad phase read it too.
  struct SegmentLanes {
    std::vector<double> x, y, z, ax, ay, az, length2;
    Vec3 start(int s) const { return Vec3(x[s], y[s], z[s]); }
    Vec3 axis(int s) const { return Vec3(ax[s], ay[s], az[s]); }
  };
  // What pair_lanes.h gives back per listed pair.
  struct GeometryLanes {
    std::vector<double> clearance, ox, oy, oz, sx, sy, sz, distance;
  };
  mutable SegmentLanes segment_lanes_;
  mutable GeometryLanes geometry_lanes_;
  // Broad-phase snapshot.
  mutable int snapshots_ = 0;
  mutable std::vector<Vec3> snap_start_, snap_end_;  // per segment
  mutable std::vector<Term> snap_terms_;             // per pair
  mutable std::vector<int> near_, far_;
  mutable std::vector<int> past_;  // far pairs past their bound, of one reuse
  mutable std::vector<Vec3> far_force_, far_torque_;  // per joint, summed over the far pairs
  mutable double far_energy_ = 0.0, far_least_ = 0.0;
  mutable int far_least_pair_ = -1;
  mutable std::vector<double> moved_;  // per segment, since the snapshot
  mutable int reuses_ = 0;             // of the current snapshot
  mutable int exact_left_ = 0;         // evaluations to do exactly before the next snapshot
  mutable bool snapshot_stale_ = false;  // the positions moved on during a back-off
};

}  // namespace untangle::solver

#pragma once
// The repulsive energy of eq. 1, G(q) = sum over pairs of 1 / D, where D is a pair's clearance
// (capsule-axis distance minus both radii), and its analytic gradient with respect to q.
//
// Gradient: by the envelope theorem the closest points may be treated as material points of their
// segments, so each pair pushes its two closest points with -dE/dD along their separation. Forces
// and torques are summed up the tree (children into parents); coordinate k of joint j with world
// axis w at the joint origin o then has dG/dq_k = w . (T_j - o x F_j), where F_j, T_j are the force
// and torque (about the world origin) on the subtree of j. Cost: O(#pairs + #joints).
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"
#include "rig/skeleton.h"

namespace untangle::solver {

struct EnergySample {
  double energy = 0.0;         // +inf when a pair touches or overlaps
  double min_clearance = 0.0;  // metres
  int closest_pair = -1;       // index into Body::pairs
};

// Evaluates G and its gradient. Holds scratch buffers: one instance per thread.
class RepulsiveEnergy {
 public:
  RepulsiveEnergy(const rig::Skeleton& skeleton, const rig::Body& body);

  // q  #coordinates pose. Fills clearances (#pairs) when given.
  EnergySample evaluate(const VecX& q, std::vector<double>* clearances = nullptr) const;
  // As evaluate, plus gradient  #coordinates dG/dq (zero on coordinates that never move).
  EnergySample evaluate_with_gradient(const VecX& q, VecX& gradient,
                                      std::vector<double>* clearances = nullptr) const;

  // Clearances of the listed pairs only (#pairs entries; the others keep their values), for
  // checks that have already ruled the rest out. Returns the smallest of them and its pair;
  // energy is left 0 (a partial sum means nothing).
  EnergySample clearances_of(const VecX& q, const std::vector<int>& pairs, std::vector<double>& clearances) const;

  // Frames of the last evaluation (valid until the next call).
  const rig::JointFrames& frames() const { return frames_; }
  const rig::Skeleton& skeleton() const { return skeleton_; }
  const rig::Body& body() const { return body_; }

 private:
  EnergySample accumulate(const VecX& q, bool with_gradient, std::vector<double>* clearances) const;
  void place_segments(const VecX& q) const;  // FK, then each segment's start and axis
  double pair_clearance(int pair, Vec3& separation, double& s) const;

  const rig::Skeleton& skeleton_;
  const rig::Body& body_;
  mutable rig::JointFrames frames_;
  mutable std::vector<Vec3> force_, torque_;
  mutable std::vector<Vec3> start_, axis_;  // per segment, of the last evaluation
  mutable std::vector<double> length2_;
};

}  // namespace untangle::solver

#pragma once
// The motion bound certification stands on: how much any pair's clearance can change over a motion,
// so that no two limbs can pass through each other between two checked states, not only at them.
//
// If every joint j turns (about any axes through its origin) through at most phi_j, a point carried
// by segment s moves at most sum_j phi_j * R_j(s), where R_j(s) is the length of the bone chain
// from joint j to the far end of s. Rotations above the lowest common ancestor of a pair move both
// segments rigidly together and leave their clearance alone, so only joints below it count. The
// clearance of a pair therefore changes by at most B = sum over both chains of phi_j * R_j.
//
// phi_j for a straight step dq in joint coordinates is at most |dx| + |dy| + |dz| (the rotation
// metric is bi-invariant), and for a slerp between two local rotations it is their angle; the
// same bound covers both, so a certified solver step is also certified as glTF plays it back.
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/skeleton.h"

namespace untangle::solver {

class ClearanceBound {
 public:
  ClearanceBound(const rig::Skeleton& skeleton, const rig::Body& body);

  // turn  #joints bound on each joint's rotation angle. Returns the bound B of pair p.
  double pair_bound(int p, const std::vector<double>& turn) const;
  // Every pair's bound at once (#pairs), for loops over all pairs: each segment's chain multiplied
  // out once, not once per pair.
  void pair_bounds(const std::vector<double>& turn, std::vector<double>& bounds) const;

  int pair_count() const { return static_cast<int>(pairs_.size()); }

 private:
  // Each segment's chain from its joint up to the root, flattened: (joint, lever arm) per link, the
  // lever being how far the segment's axis reaches from that joint's origin. A pair's bound sums
  // turn * lever over its first segment's first links_a links, then its second's first links_b
  // (those below the pair's lowest common ancestor), in that order.
  std::vector<int> chain_offsets_;  // per segment, into joints_ and levers_ (and terms_)
  std::vector<int> joints_;
  std::vector<double> levers_;
  struct PairChains {
    int a, links_a;  // segment a and how many of its links count
    int b, links_b;
  };
  std::vector<PairChains> pairs_;
  // pair_bounds' plan per pair: its first segment's running sum to start from (or a slot kept 0),
  // then `links` terms of its second segment from `first`. Pairs with as many links come in fours
  // (quads_, summed side by side); the rest one by one (singles_).
  struct LinkSum {
    int pair, start, first, links;
  };
  std::vector<LinkSum> quads_, singles_;
  // Scratch of pair_bounds, per link: its term turn * lever, and the running sum of its segment's
  // terms up to and with it. A pair starts from its first segment's running sum and adds its second
  // segment's terms one by one: the same additions in the same order as summing its links anew,
  // so pair_bound and pair_bounds agree to the bit and with what the bounds were before sharing.
  mutable std::vector<double> terms_, running_;
};

// Per-joint turn bound of a straight step in joint coordinates: |dx| + |dy| + |dz|.
std::vector<double> turn_of_step(const rig::Skeleton& skeleton, const VecX& dq);
// The same into `turn` (#joints), for loops that reuse one buffer.
void turn_of_step(const rig::Skeleton& skeleton, const VecX& dq, std::vector<double>& turn);

// B is linear in the turn, so a share u of a straight step has u times the step's bound: the
// solver's look-ahead, a bisected sub-interval and a straight step's samples take their bounds from
// the whole step's instead of summing every pair's chain again.

// Largest s in [0, 1] such that for every pair B(s * dq) <= keep * clearance: the step s * dq
// cannot bring any pair closer than (1 - keep) of its current clearance.
double certified_fraction(const ClearanceBound& bound, const rig::Skeleton& skeleton,
                          const std::vector<double>& clearances, const VecX& dq, double keep = 0.5);
// The same from the step's pair bounds B(dq) (ClearanceBound::pair_bounds of its turn).
double certified_fraction(const std::vector<double>& step_bounds, const std::vector<double>& clearances,
                          double keep = 0.5);

// A pair stays above `margin` along a straight motion with clearance bound b whose ends have
// clearances c0 and c1: its clearance changes by at most b per unit of the motion, so it stays
// above (c0 + c1 - b) / 2. The one test ends_certify and the motion checker's bisection make.
inline bool ends_hold(double c0, double c1, double b, double margin) { return c0 + c1 - b > 2.0 * margin; }

// A straight step whose turn bound is `turn`, with clearances c0 and c1 at its two ends, certified
// above `margin` by its ends alone: ends_hold for every pair.
bool ends_certify(const ClearanceBound& bound, const std::vector<double>& turn, const std::vector<double>& c0,
                  const std::vector<double>& c1, double margin = 0.0);

}  // namespace untangle::solver

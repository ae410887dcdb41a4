#pragma once
// The certified pieces smoothing (smooth.h) is built from, shared by its stages (smooth.cc) and
// its relaxation (smooth_relax.cc): poses that carry their clearances, the certified straight step,
// and clearances bounded from a nearby pose instead of evaluated whole. Internal to the solver.
#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/pin.h"
#include "rig/skeleton.h"
#include "solver/certify.h"
#include "solver/pin_hold.h"

namespace untangle::solver::smoothing {

// A pose with the clearance of every pair (#pairs), so that no stage evaluates a pose twice.
// Resampled frames get theirs only when a stage reads them (Smoother::clearances): most output
// frames lie on one certified piece and are never moved, and are never evaluated.
struct Pose {
  VecX q;
  std::vector<double> c;
  bool known = false;  // c is filled
};

inline double least_of(const std::vector<double>& c) {
  return c.empty() ? std::numeric_limits<double>::infinity() : *std::min_element(c.begin(), c.end());
}

class Smoother {
 public:
  // margin: the clearance a smoothed step keeps where the raw path had more than that.
  // certify_steps: SmoothOptions::certify_steps.
  Smoother(const rig::Skeleton& skeleton, const rig::Body& body, double margin, std::vector<rig::Pin> pins,
           double pin_tolerance, bool certify_steps = true)
      : skeleton_(skeleton),
        checker_(skeleton, body),
        margin_(margin),
        pins_(std::move(pins)),
        pin_tolerance_(pin_tolerance),
        certify_steps_(certify_steps) {}

  // The margin a stage keeps where `local` is what it may give up to: never above the smoothing's
  // margin, never below the floor.
  double kept(double local) const { return std::max(floor_, std::min(margin_, local)); }
  // From here on no stage comes closer than `path` came anywhere (or the margin, if that is less):
  // the coarse stages cut the shortcut's corners far, and without a floor each would give up half
  // the clearance of the last.
  void hold_floor(const std::vector<Pose>& path) {
    floor_ = margin_;
    for (const Pose& p : path) floor_ = std::min(floor_, least_of(p.c));
  }
  Pose pose(const VecX& q) const {
    Pose p{q, {}, false};
    clearances(p);
    return p;
  }
  const std::vector<double>& clearances(Pose& p) const {
    if (!p.known) checker_.energy().evaluate(p.q, &p.c);
    p.known = true;
    return p.c;
  }
  bool holds_pins(const VecX& q) const {
    return pins_.empty() || worst_pin_drift(skeleton_, q, pins_, pin_frames_) <= pin_tolerance_;
  }

  // Certified primitives (smoother.cc).
  bool straight(Pose& a, Pose& b, double margin) const;
  bool moved_clear(Pose& from, Pose& to, double margin) const;
  // The same for a move that is `share` of a step whose pair bounds are `step_bounds`.
  bool moved_clear(Pose& from, Pose& to, double margin, const std::vector<double>& step_bounds, double share) const;
  double bound_from(const Pose& from, Pose& to, double exact_below) const;
  double bound_from(const Pose& from, Pose& to, double exact_below, const std::vector<double>& step_bounds,
                    double share) const;

  // Stages (smooth.cc).
  std::vector<Pose> shortcut(const std::vector<VecX>& path) const;
  std::vector<Pose> round_corners(std::vector<Pose> p, int iterations, double spacing) const;
  std::vector<Pose> resample(const std::vector<Pose>& path, int count) const;

  // Relaxation (smooth_relax.cc).
  void relax_corners(std::vector<Pose>& p, double threshold_deg, int iterations) const;

 private:
  // original[i]: frame i before its first move (an empty pose when it has not moved).
  void certify_relaxed(std::vector<Pose>& p, const std::vector<Pose>& original, const std::vector<double>& margin) const;

  const rig::Skeleton& skeleton_;
  MotionChecker checker_;
  double margin_;
  double floor_ = 0.0;
  std::vector<rig::Pin> pins_;
  double pin_tolerance_;
  bool certify_steps_;
  mutable rig::JointFrames pin_frames_;
  mutable std::vector<int> open_;  // scratch of bound_from
  mutable std::vector<double> bounds_;           // scratch of bound_from
  mutable std::vector<double> straight_bounds_;  // scratch of straight
  mutable Pose samples_[2];  // scratch of straight
};

}  // namespace untangle::solver::smoothing

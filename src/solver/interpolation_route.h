#pragma once
// The one interpolation route, the same for the CLI and the editor's solver thread, steppable so the
// editor can stream every stage of it: the direct walk (Interpolator); when it stalls, each front
// unfolds from where the walk left it, and a second walk joins the two unfolded poses. The motion is
// A's walk, A's unfolding, the join, then B's unfolding and B's walk, reversed. Every step of every
// stage is certified, so the whole route is.
#include <memory>
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/skeleton.h"
#include "solver/interpolate.h"
#include "solver/unfold.h"

namespace untangle::solver {

class InterpolationRoute {
 public:
  enum class Stage { kDirect, kUnfoldA, kUnfoldB, kJoin, kMet, kFailed };

  InterpolationRoute(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& a, const VecX& b,
                     InterpolateOptions options);

  // One iteration of the stage that runs; false once the route has met or failed.
  bool step();

  Stage stage() const { return stage_; }
  bool finished() const { return stage_ == Stage::kMet || stage_ == Stage::kFailed; }
  // A pose could not start a walk: it already touches (the route fails at once).
  bool touching_start() const { return touching_start_; }
  int iterations() const;  // walk iterations and unfolding steps, over all stages
  // The two poses the route is working between now (the fronts, or an unfolding and its partner).
  const VecX& front(int i) const;
  double energy(int i) const;
  double min_clearance() const;
  // The motion once met (front() == a, back() == b exactly); `stopped` marks a caller's stop.
  InterpolateResult result(bool stopped = false) const;

 private:
  UnfoldOptions unfold_options() const;
  void start_fallback();
  void start_join();

  const rig::Skeleton& skeleton_;
  const rig::Body& body_;
  VecX a_, b_;
  InterpolateOptions options_;
  Stage stage_ = Stage::kDirect;
  bool touching_start_ = false;
  Interpolator direct_;
  std::unique_ptr<Unfolder> unfolding_;  // the unfold stage that runs
  std::vector<VecX> unfolded_[2];        // each front's unfolding, from where the walk left it
  double unfolded_energy_[2] = {0.0, 0.0}, unfolded_clearance_[2] = {0.0, 0.0};  // at its end
  std::unique_ptr<Interpolator> join_;
  int direct_iterations_ = 0;
  double stalled_gap_ = 0.0;
};

}  // namespace untangle::solver

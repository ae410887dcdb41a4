#include "solver/interpolation_route.h"

#include <sstream>

namespace untangle::solver {

InterpolationRoute::InterpolationRoute(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& a,
                                       const VecX& b, InterpolateOptions options)
    : skeleton_(skeleton), body_(body), a_(a), b_(b), options_(std::move(options)),
      direct_(skeleton, body, a, b, options_) {
  if (direct_.stuck()) {  // a start pose touches: nothing can walk from it
    touching_start_ = true;
    stage_ = Stage::kFailed;
  }
}

bool InterpolationRoute::step() {
  switch (stage_) {
    case Stage::kDirect:
      if (direct_.step()) return true;
      direct_iterations_ = direct_.iterations();
      stalled_gap_ = direct_.gap();
      if (direct_.met()) {
        stage_ = Stage::kMet;
      } else if (options_.allow_fallback) {
        start_fallback();
      } else {
        stage_ = Stage::kFailed;
      }
      return !finished();
    case Stage::kUnfoldA:
    case Stage::kUnfoldB: {
      const int side = stage_ == Stage::kUnfoldA ? 0 : 1;
      if (unfolding_->step()) unfolded_[side].push_back(unfolding_->pose());
      if (unfolding_->reason() == StopReason::kRunning) return true;
      unfolded_energy_[side] = unfolding_->energy();
      unfolded_clearance_[side] = unfolding_->min_clearance();
      if (side == 0) {
        stage_ = Stage::kUnfoldB;
        unfolding_ = std::make_unique<Unfolder>(skeleton_, body_, direct_.front(1), unfold_options());
        unfolded_[1] = {direct_.front(1)};
      } else {
        start_join();
      }
      return true;
    }
    case Stage::kJoin:
      if (join_->step()) return true;
      stage_ = join_->met() ? Stage::kMet : Stage::kFailed;
      return false;
    case Stage::kMet:
    case Stage::kFailed:
      return false;
  }
  return false;
}

UnfoldOptions InterpolationRoute::unfold_options() const {
  UnfoldOptions o = options_.unfold;
  o.pins = options_.pins;
  return o;
}

void InterpolationRoute::start_fallback() {
  stage_ = Stage::kUnfoldA;
  unfolding_ = std::make_unique<Unfolder>(skeleton_, body_, direct_.front(0), unfold_options());
  unfolded_[0] = {direct_.front(0)};
}

void InterpolationRoute::start_join() {
  stage_ = Stage::kJoin;
  unfolding_.reset();
  InterpolateOptions inner = options_;
  inner.allow_fallback = false;
  join_ = std::make_unique<Interpolator>(skeleton_, body_, unfolded_[0].back(), unfolded_[1].back(), inner);
}

int InterpolationRoute::iterations() const {
  int n = stage_ == Stage::kDirect ? direct_.iterations() : direct_iterations_;
  n += static_cast<int>(unfolded_[0].size() + unfolded_[1].size());
  if (join_) n += join_->iterations();
  return n;
}

const VecX& InterpolationRoute::front(int i) const {
  if (join_) return join_->front(i);
  if (unfolding_) {
    // Unfolding A: B waits where the walk left it. Unfolding B: A waits unfolded.
    const int side = stage_ == Stage::kUnfoldA ? 0 : 1;
    if (i == side) return unfolding_->pose();
    return side == 0 ? direct_.front(1) : unfolded_[0].back();
  }
  return direct_.front(i);
}

double InterpolationRoute::energy(int i) const {
  if (join_) return join_->energy(i);
  if (unfolding_) {
    const int side = stage_ == Stage::kUnfoldA ? 0 : 1;
    if (i == side) return unfolding_->energy();
    return side == 0 ? direct_.energy(1) : unfolded_energy_[0];
  }
  return direct_.energy(i);
}

double InterpolationRoute::min_clearance() const {
  if (join_) return join_->min_clearance();
  if (stage_ == Stage::kUnfoldA) return std::min(unfolding_->min_clearance(), direct_.min_clearance());
  if (stage_ == Stage::kUnfoldB) return std::min(unfolding_->min_clearance(), unfolded_clearance_[0]);
  return direct_.min_clearance();
}

InterpolateResult InterpolationRoute::result(bool stopped) const {
  InterpolateResult r;
  r.iterations = iterations();
  r.stopped = stopped && stage_ != Stage::kMet;
  std::ostringstream detail;
  const bool fell_back = stage_ != Stage::kDirect && !direct_.met() && options_.allow_fallback && !touching_start_;
  if (fell_back)
    detail << "the direct walk stalled " << stalled_gap_ << " rad apart after " << direct_iterations_ << " iterations; ";
  if (stage_ == Stage::kMet) {
    r.success = true;
    if (!join_) {
      r.route = Route::kDirect;
      r.path = direct_.joined_path();
      detail << "the fronts met after " << r.iterations << " iterations";
    } else {
      r.route = Route::kThroughUnfolded;
      // A's walk, A's unfolding, the join, B's unfolding reversed, B's walk reversed; each piece
      // starts where the one before it ends, so the shared pose is kept once.
      const std::vector<VecX> walk = direct_.joined_path();
      const size_t a_walk = direct_.trajectory(0).size();
      r.path.assign(walk.begin(), walk.begin() + a_walk);
      r.path.insert(r.path.end(), unfolded_[0].begin() + 1, unfolded_[0].end());
      const std::vector<VecX> middle = join_->joined_path();
      r.path.insert(r.path.end(), middle.begin() + 1, middle.end() - 1);
      r.path.insert(r.path.end(), unfolded_[1].rbegin(), unfolded_[1].rend() - 1);
      r.path.insert(r.path.end(), walk.begin() + a_walk, walk.end());
      detail << "went through both unfolded poses (" << unfolded_[0].size() + unfolded_[1].size()
             << " unfolding steps from where the walk stopped)";
    }
    blend_fixed_coordinates(skeleton_, a_, b_, r.path);
  } else {
    r.route = Route::kFailed;
    r.gap = join_ ? join_->gap() : direct_.gap();
    if (r.stopped)
      detail << "stopped by its caller " << r.gap << " rad apart after " << r.iterations << " iterations";
    else if (join_)
      detail << "the unfolded poses could not be joined either (" << r.gap << " rad apart)";
    else if (!fell_back)
      detail << "the walk stalled " << r.gap << " rad apart after " << r.iterations << " iterations";
  }
  r.detail = detail.str();
  return r;
}

}  // namespace untangle::solver

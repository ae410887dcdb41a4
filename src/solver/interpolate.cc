#include "solver/interpolate.h"

#include <cmath>

#include "solver/interpolation_route.h"

namespace untangle::solver {

const char* route_name(Route route) {
  switch (route) {
    case Route::kDirect: return "direct";
    case Route::kThroughUnfolded: return "through unfolded poses";
    case Route::kFailed: return "failed";
  }
  return "unknown";
}

Interpolator::Interpolator(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& a, const VecX& b,
                           InterpolateOptions options)
    : skeleton_(skeleton),
      energies_{RepulsiveEnergy(skeleton, body, options.broad_phase), RepulsiveEnergy(skeleton, body, options.broad_phase)},
      checker_(skeleton, body),
      options_(std::move(options)) {
  for (int k = 0; k < skeleton.coordinate_count(); ++k)
    if (!skeleton.is_free(k)) held_.push_back(k);
  fronts_[0].trajectory.push_back(a);
  fronts_[1].trajectory.push_back(b);
  for (Front& f : fronts_) f.look = LookAhead(options_.look_ahead);
  evaluate(0);
  evaluate(1);
  best_gap_ = gap();
  if (!std::isfinite(fronts_[0].sample.energy) || !std::isfinite(fronts_[1].sample.energy)) stuck_ = true;
}

void Interpolator::evaluate(int front) {
  Front& f = fronts_[front];
  f.sample = energies_[front].evaluate_with_gradient(f.trajectory.back(), f.gradient, &f.clearances);
}

double Interpolator::gap() const {
  gap_ = front(1) - front(0);
  for (int k : held_) gap_[k] = 0.0;
  return gap_.norm();
}

double Interpolator::min_clearance() const {
  return std::min(fronts_[0].sample.min_clearance, fronts_[1].sample.min_clearance);
}

bool Interpolator::step() {
  if (met_ || stuck_) return false;
  if (iterations_ >= options_.max_iterations) {
    stuck_ = true;
    return false;
  }
  ++iterations_;
  const int h = fronts_[0].sample.energy > fronts_[1].sample.energy ? 0 : 1;
  Front& mover = fronts_[h];
  const Front& other = fronts_[1 - h];
  const VecX& target = other.trajectory.back();
  const VecX& q = mover.trajectory.back();
  delta_ = target - q;
  for (int k : held_) delta_[k] = 0.0;
  const double distance = delta_.norm();

  // Close enough: join by one straight step if it is certified. Both ends' clearances are known
  // (exact, or lower bounds under the broad phase): only the step between them is checked.
  if (distance < 1e-12 ||
      (distance < options_.meet_tolerance && checker_.step_clear(q, mover.clearances, target, other.clearances, 0.0))) {
    met_ = true;
    return false;
  }

  const rig::JointFrames& frames = energies_[h].frames();  // of the mover's last evaluation
  Projection projected = project_step(skeleton_, frames, q, delta_, options_.pins, &mover.gradient, options_.projection);
  if (projected.energy_row_singular || projected.step.norm() < 1e-12)
    projected = project_step(skeleton_, frames, q, -mover.gradient, options_.pins, nullptr, options_.projection);
  const double norm = projected.step.norm();
  if (norm > 1e-12) {
    dq_ = projected.step * (std::min(options_.step, distance) / norm);
    dq_ *= limit_fraction(skeleton_, q, dq_);
    const double taken = certified_step(energies_[h], checker_, q, mover.clearances, mover.sample.energy, dq_,
                                        options_.keep_clearance, end_, mover.look);
    if (taken > 0.0 && dq_.norm() > 0.0) {
      mover.trajectory.push_back(end_.q);
      mover.sample = end_.sample;
      mover.gradient.swap(end_.gradient);
      mover.clearances.swap(end_.clearances);
    }  // else end_ was q itself: frames() are still the mover's
  }
  const double g = gap();
  if (g < best_gap_ * 0.99) {
    best_gap_ = g;
    best_gap_iteration_ = iterations_;
  } else if (iterations_ - best_gap_iteration_ > options_.stall_window) {
    stuck_ = true;
    return false;
  }
  return true;
}

std::vector<VecX> Interpolator::joined_path() const {
  std::vector<VecX> path = fronts_[0].trajectory;
  path.insert(path.end(), fronts_[1].trajectory.rbegin(), fronts_[1].trajectory.rend());
  return path;
}

void blend_fixed_coordinates(const rig::Skeleton& skeleton, const VecX& a, const VecX& b, std::vector<VecX>& path) {
  if (path.size() < 2) return;
  std::vector<double> arc(path.size(), 0.0);
  for (size_t k = 1; k < path.size(); ++k) arc[k] = arc[k - 1] + (path[k] - path[k - 1]).norm();
  for (size_t k = 0; k < path.size(); ++k) {
    const double u = arc.back() > 0.0 ? arc[k] / arc.back() : static_cast<double>(k) / (path.size() - 1);
    for (int c = 0; c < skeleton.coordinate_count(); ++c)
      if (!skeleton.is_free(c)) path[k][c] = a[c] + u * (b[c] - a[c]);
  }
  path.front() = a;
  path.back() = b;
}

InterpolateResult interpolate(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& a, const VecX& b,
                              const InterpolateOptions& options) {
  InterpolationRoute route(skeleton, body, a, b, options);
  bool stopped = false;
  while (!(stopped = options.keep_going && !options.keep_going()) && route.step()) {
  }
  return route.result(stopped);
}

}  // namespace untangle::solver

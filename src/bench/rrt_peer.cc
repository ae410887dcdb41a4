#include "bench/rrt_peer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "solver/energy.h"
#include "solver/interpolate.h"

namespace untangle::bench {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// A free coordinate without limits still needs a finite box to sample in: one full turn either
// way covers every rotation an Euler coordinate can describe.
constexpr double kUnlimitedHalfRange = 3.14159265358979323846;

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// Free coordinates of q <-> OMPL states; the others keep the template pose's values.
class Coordinates {
 public:
  Coordinates(const rig::Skeleton& skeleton, const VecX& template_pose) : pose_(template_pose) {
    for (int k = 0; k < skeleton.coordinate_count(); ++k)
      if (skeleton.is_free(k)) free_.push_back(k);
  }
  int size() const { return static_cast<int>(free_.size()); }
  int coordinate(int i) const { return free_[i]; }

  void to_state(const VecX& q, ob::State* state) const {
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < size(); ++i) values[i] = q[free_[i]];
  }
  VecX to_pose(const ob::State* state) const {
    VecX q = pose_;
    const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < size(); ++i) q[free_[i]] = values[i];
    return q;
  }

 private:
  VecX pose_;
  std::vector<int> free_;
};

// Valid = every pair clear, the same test as the solver's (min clearance > 0). OMPL plans on one
// thread here, so one energy (with its scratch buffers) serves every call.
class ClearanceValidity : public ob::StateValidityChecker {
 public:
  ClearanceValidity(const ob::SpaceInformationPtr& si, const Coordinates& coordinates, const rig::Skeleton& skeleton,
                    const rig::Body& body)
      : ob::StateValidityChecker(si), coordinates_(coordinates), energy_(skeleton, body) {}
  bool isValid(const ob::State* state) const override { return clearance(state) > 0.0; }
  double clearance(const ob::State* state) const override {
    return energy_.evaluate(coordinates_.to_pose(state)).min_clearance;
  }

 private:
  const Coordinates& coordinates_;
  solver::RepulsiveEnergy energy_;
};

// OMPL seeds each random generator from one process-wide sequence, so a second plan in the same
// run would sample differently. These take a local seed instead: every call plans the same path.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, unsigned seed) : ob::RealVectorStateSampler(space) { rng_.setLocalSeed(seed); }
};
class SeededRrtConnect : public og::RRTConnect {
 public:
  SeededRrtConnect(const ob::SpaceInformationPtr& si, unsigned seed) : og::RRTConnect(si) { rng_.setLocalSeed(seed); }
};
class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, unsigned seed) : og::PathSimplifier(si) { rng_.setLocalSeed(seed); }
};

// The joint-limit box, widened to hold both poses (a file may sit a hair past its own limits).
ob::RealVectorBounds limit_box(const rig::Skeleton& skeleton, const Coordinates& c, const VecX& a, const VecX& b) {
  ob::RealVectorBounds bounds(c.size());
  for (int i = 0; i < c.size(); ++i) {
    const int k = c.coordinate(i);
    const double lo = std::isfinite(skeleton.lower(k)) ? skeleton.lower(k) : -kUnlimitedHalfRange;
    const double hi = std::isfinite(skeleton.upper(k)) ? skeleton.upper(k) : kUnlimitedHalfRange;
    bounds.setLow(i, std::min({lo, a[k], b[k]}));
    bounds.setHigh(i, std::max({hi, a[k], b[k]}));
  }
  return bounds;
}

}  // namespace

RrtPeerResult plan_rrt_connect(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& a, const VecX& b,
                               const RrtPeerOptions& options) {
  // OMPL's progress lines would interleave with the benchmark's table; its warnings still show.
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const Coordinates coordinates(skeleton, a);
  auto space = std::make_shared<ob::RealVectorStateSpace>(coordinates.size());
  space->setBounds(limit_box(skeleton, coordinates, a, b));
  const unsigned seed = options.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ClearanceValidity>(si, coordinates, skeleton, body));
  si->setStateValidityCheckingResolution(options.validity_resolution);
  si->setup();

  ob::ScopedState<> start(space), goal(space);
  coordinates.to_state(a, start.get());
  coordinates.to_state(b, goal.get());
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(start, goal);

  SeededRrtConnect planner(si, seed);  // default range: OMPL picks it from the space's extent
  planner.setProblemDefinition(problem);
  planner.setup();

  RrtPeerResult result;
  const auto plan_start = Clock::now();
  const ob::PlannerStatus status = planner.solve(ob::timedPlannerTerminationCondition(options.time_limit));
  result.plan_ms = ms_since(plan_start);
  result.status = status.asString();
  result.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (!result.solved) return result;

  og::PathGeometric path(*problem->getSolutionPath()->as<og::PathGeometric>());
  result.planned_states = static_cast<int>(path.getStateCount());
  if (options.simplify) {
    const auto simplify_start = Clock::now();
    SeededSimplifier(si, seed).simplifyMax(path);
    result.simplify_ms = ms_since(simplify_start);
  }
  for (const ob::State* state : path.getStates()) result.path.push_back(coordinates.to_pose(state));
  // As the solver's paths do: a root (or locked axis) that differs between the poses moves along the
  // path, so the path ends on b itself. Neither changes any clearance the planner judged.
  solver::blend_fixed_coordinates(skeleton, a, b, result.path);
  return result;
}

}  // namespace untangle::bench

#include "solver/certify.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "rig/euler.h"
#include "rig/forward_kinematics.h"

namespace untangle::solver {

namespace {

// Bisection of one interval [u0, u1] of a motion, given how to measure the listed pairs at a fraction u
// (posing it by coordinates or by rotations, as the motion is given) and every pair's clearance bound
// over the whole interval: between two fractions it is their distance times that (each joint's turn
// grows linearly along a straight step and along a slerp).
struct Interval {
  std::function<EnergySample(const RepulsiveEnergy&, double, const std::vector<int>&, std::vector<double>&)>
      clearances_at;
  const std::vector<double>* bounds = nullptr;  // per pair, from u = 0 to u = 1 ...
  double share = 1.0;                           // ... times this
  double t0 = 0.0, t1 = 1.0;  // times reported for u = 0 and u = 1
};

void note(MotionCheck& result, const EnergySample& s, double t) {
  ++result.checked_instants;
  if (s.min_clearance < result.min_clearance) {
    result.min_clearance = s.min_clearance;
    result.min_clearance_time = t;
  }
}

void mark_contact(MotionCheck& result, const EnergySample& s, double t) {
  result.intersection_free = false;
  result.first_contact_time = t;
  result.contact_pair = s.closest_pair;
}

// One key interval's bisection: what it may spend and what it has spent.
struct Search {
  const RepulsiveEnergy& energy;
  const Interval& iv;
  double margin;
  const CheckBudget& budget;
  int poses = 0;  // evaluated so far inside this key interval
  MotionCheck& result;
};

void mark_stop(Search& search, CheckStop why, int closest_pair) {
  search.result.intersection_free = false;
  search.result.stop = why;
  search.result.stop_t0 = search.iv.t0;
  search.result.stop_t1 = search.iv.t1;
  search.result.contact_pair = closest_pair;
}

// Returns false (result filled) when some instant has clearance at or below the margin, or when
// the search ran out of budget before it could tell.
bool bisect(Search& search, double u0, double u1, const std::vector<double>& c0, const std::vector<double>& c1,
            const std::vector<int>& pending) {
  const double width = std::abs(u1 - u0) * search.iv.share;
  const double* bounds = search.iv.bounds->data();
  std::vector<int> open;
  for (int p : pending)
    if (!ends_hold(c0[p], c1[p], width * bounds[p], search.margin)) open.push_back(p);
  if (open.empty()) return true;
  if (search.budget.keep_going && !search.budget.keep_going()) {
    mark_stop(search, CheckStop::kStopped, open.front());
    return false;
  }
  if (search.poses >= search.budget.poses_per_interval) {
    mark_stop(search, CheckStop::kBudget, open.front());
    return false;
  }
  const double um = 0.5 * (u0 + u1);
  const double tm = search.iv.t0 + um * (search.iv.t1 - search.iv.t0);
  // Only the open pairs can reach the margin inside [u0, u1]: the others are not evaluated.
  std::vector<double> cm;
  const EnergySample s = search.iv.clearances_at(search.energy, um, open, cm);
  ++search.poses;
  note(search.result, s, tm);
  if (s.min_clearance <= search.margin) {
    mark_contact(search.result, s, tm);
    return false;
  }
  if (u1 - u0 <= kCheckFloor) {
    mark_stop(search, CheckStop::kFloor, s.closest_pair);
    return false;
  }
  return bisect(search, u0, um, c0, cm, open) && bisect(search, um, u1, cm, c1, open);
}

std::vector<int> all_pairs(const rig::Body& body) {
  std::vector<int> all(body.pairs.size());
  for (size_t p = 0; p < all.size(); ++p) all[p] = static_cast<int>(p);
  return all;
}

// Evaluates every key, then certifies each interval (make_interval(k, bounds) spans keys k and
// k + 1, its pair bounds put in `bounds`).
MotionCheck check_keys(const RepulsiveEnergy& energy, const std::vector<int>& all, const std::vector<double>& times,
                       double margin, const CheckBudget& budget,
                       const std::function<EnergySample(int, std::vector<double>&)>& evaluate_key,
                       const std::function<Interval(int, std::vector<double>&)>& make_interval) {
  MotionCheck result;
  result.min_clearance = std::numeric_limits<double>::infinity();
  std::vector<double> prev, next, bounds;
  for (size_t k = 0; k < times.size(); ++k) {
    const EnergySample s = evaluate_key(static_cast<int>(k), next);
    note(result, s, times[k]);
    if (s.min_clearance <= margin) {
      mark_contact(result, s, times[k]);
      return result;
    }
    if (k > 0) {
      Interval iv = make_interval(static_cast<int>(k) - 1, bounds);
      iv.t0 = times[k - 1];
      iv.t1 = times[k];
      Search search{energy, iv, margin, budget, 0, result};
      if (!bisect(search, 0.0, 1.0, prev, next, all)) return result;
    }
    prev.swap(next);
  }
  return result;
}


// One key interval's per-joint slerp, with what stays the same along it worked out once per joint
// instead of at every bisected instant: each joint's rotation angle between the keys (its turn is
// that times the fraction of the interval) and the slerp's half-angle and its sine. at(u) does
// Eigen's Quaternion::slerp arithmetic step for step, so the poses are the same to the bit.
class KeySlerp {
 public:
  KeySlerp(const std::vector<Quat>& a, const std::vector<Quat>& b) : a_(a), b_(b), joints_(a.size()) {
    const double one = 1.0 - std::numeric_limits<double>::epsilon();
    for (size_t j = 0; j < a.size(); ++j) {
      Joint& s = joints_[j];
      s.angle = rig::rotation_angle_between(a[j], b[j]);
      const double d = a[j].dot(b[j]);
      s.negate = d < 0.0;
      s.linear = std::abs(d) >= one;
      if (!s.linear) {
        s.theta = std::acos(std::abs(d));
        s.sin_theta = std::sin(s.theta);
      }
    }
  }

  std::vector<Quat> at(double u) const {
    std::vector<Quat> out(joints_.size());
    for (size_t j = 0; j < joints_.size(); ++j) {
      const Joint& s = joints_[j];
      double scale0 = 1.0 - u, scale1 = u;
      if (!s.linear) {
        scale0 = std::sin((1.0 - u) * s.theta) / s.sin_theta;
        scale1 = std::sin(u * s.theta) / s.sin_theta;
      }
      if (s.negate) scale1 = -scale1;
      out[j] = Quat(scale0 * a_[j].coeffs() + scale1 * b_[j].coeffs());
    }
    return out;
  }

  double angle(int j) const { return joints_[j].angle; }

 private:
  struct Joint {
    double angle = 0.0, theta = 0.0, sin_theta = 1.0;
    bool negate = false, linear = true;
  };
  std::vector<Quat> a_, b_;
  std::vector<Joint> joints_;
};

// The straight step from a to b (both outlive the interval), its pair bounds `bounds` times `share`.
Interval straight_interval(const VecX& a, const VecX& b, const std::vector<double>& bounds, double share) {
  Interval iv;
  iv.clearances_at = [&a, &b](const RepulsiveEnergy& energy, double u, const std::vector<int>& pairs,
                              std::vector<double>& c) { return energy.clearances_of(a + u * (b - a), pairs, c); };
  iv.bounds = &bounds;
  iv.share = share;
  return iv;
}

}  // namespace

MotionChecker::MotionChecker(const rig::Skeleton& skeleton, const rig::Body& body)
    : skeleton_(skeleton), body_(body), energy_(skeleton, body), bound_(skeleton, body), all_pairs_(all_pairs(body)) {}

MotionCheck MotionChecker::check_keyed(const rig::KeyedMotion& motion, double margin, const CheckBudget& budget) const {
  const int n = skeleton_.joint_count();
  const bool hold = motion.interpolation == rig::KeyInterpolation::kStep;
  // Keys and instants are posed by their quaternions, as players pose them: no Euler angles between.
  auto evaluate_key = [&](int k, std::vector<double>& c) { return energy_.evaluate_rotations(motion.rotation[k], &c); };
  std::vector<double> turn(n);
  auto make_interval = [&](int k, std::vector<double>& bounds) {
    const auto slerp = std::make_shared<const KeySlerp>(motion.rotation[k], motion.rotation[hold ? k : k + 1]);
    Interval iv;
    iv.clearances_at = [slerp](const RepulsiveEnergy& energy, double u, const std::vector<int>& pairs,
                               std::vector<double>& c) { return energy.clearances_of_rotations(slerp->at(u), pairs, c); };
    for (int j = 0; j < n; ++j) turn[j] = slerp->angle(j);
    bound_.pair_bounds(turn, bounds);
    iv.bounds = &bounds;
    return iv;
  };
  return check_keys(energy_, all_pairs_, motion.times, margin, budget, evaluate_key, make_interval);
}

MotionCheck MotionChecker::check_path(const std::vector<VecX>& path, double margin, const CheckBudget& budget) const {
  std::vector<double> times(path.size());
  for (size_t k = 0; k < path.size(); ++k) times[k] = static_cast<double>(k);
  auto evaluate_key = [&](int k, std::vector<double>& c) { return energy_.evaluate(path[k], &c); };
  auto make_interval = [&](int k, std::vector<double>& bounds) {
    step_bounds(path[k + 1] - path[k], bounds);
    return straight_interval(path[k], path[k + 1], bounds, 1.0);
  };
  return check_keys(energy_, all_pairs_, times, margin, budget, evaluate_key, make_interval);
}

void MotionChecker::step_bounds(const VecX& dq, std::vector<double>& bounds) const {
  turn_of_step(skeleton_, dq, turn_);
  bound_.pair_bounds(turn_, bounds);
}

bool MotionChecker::step_clear(const VecX& a, const std::vector<double>& clearance_a, const VecX& b,
                               const std::vector<double>& clearance_b, double margin) const {
  step_bounds(b - a, bounds_);
  return step_clear(a, clearance_a, b, clearance_b, margin, bounds_, 1.0);
}

bool MotionChecker::step_clear(const VecX& a, const std::vector<double>& clearance_a, const VecX& b,
                               const std::vector<double>& clearance_b, double margin,
                               const std::vector<double>& step_bounds, double share) const {
  MotionCheck result;
  result.min_clearance = std::numeric_limits<double>::infinity();
  const Interval iv = straight_interval(a, b, step_bounds, share);
  const CheckBudget budget;
  Search search{energy_, iv, margin, budget, 0, result};
  return bisect(search, 0.0, 1.0, clearance_a, clearance_b, all_pairs_);
}

double certified_step(const RepulsiveEnergy& energy, const MotionChecker& checker, const VecX& q,
                      const std::vector<double>& clearances, double energy_at_q, const VecX& dq, double keep,
                      StepEnd& end, LookAhead& look) {
  checker.step_bounds(dq, look.step_bounds);
  const double safe = certified_fraction(look.step_bounds, clearances, keep);
  const double grown = std::min(look.most, 2.0 * look.factor);
  if (safe < 1.0 && look.factor >= 2.0) {
    const double reach = std::min(1.0, look.factor * safe);
    end.q = q + reach * dq;
    end.sample = energy.evaluate_with_gradient(end.q, end.gradient, &end.clearances);
    bool kept = end.sample.min_clearance > 0.0 && end.sample.energy <= energy_at_q;
    for (size_t p = 0; p < clearances.size() && kept; ++p) kept = end.clearances[p] >= (1.0 - keep) * clearances[p];
    if (kept && checker.step_clear(q, clearances, end.q, end.clearances, 0.0, look.step_bounds, reach)) {
      look.factor = grown;
      return reach;
    }
    look.factor *= 0.5;
  } else {
    look.factor = grown;
  }
  end.q = q + safe * dq;
  end.sample = energy.evaluate_with_gradient(end.q, end.gradient, &end.clearances);
  return safe;
}

MotionCheck check_keyed_motion(const rig::Skeleton& skeleton, const rig::Body& body,
                               const rig::KeyedMotion& motion, double margin) {
  return MotionChecker(skeleton, body).check_keyed(motion, margin);
}

MotionCheck check_path(const rig::Skeleton& skeleton, const rig::Body& body, const std::vector<VecX>& path,
                       double margin) {
  return MotionChecker(skeleton, body).check_path(path, margin);
}

}  // namespace untangle::solver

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

// Chain length from joint `from` down to joint `to` (from must be an ancestor of to).
double chain_length(const rig::Skeleton& skeleton, int from, int to) {
  double length = 0.0;
  for (int j = to; j != from; j = skeleton.joint(j).parent) length += skeleton.joint(j).offset.norm();
  return length;
}

int lowest_common_ancestor(const rig::Skeleton& skeleton, int a, int b) {
  for (int j = a; j >= 0; j = skeleton.joint(j).parent)
    if (skeleton.is_ancestor_or_self(j, b)) return j;
  return 0;
}

}  // namespace

ClearanceBound::ClearanceBound(const rig::Skeleton& skeleton, const rig::Body& body) {
  offsets_.push_back(0);
  for (const rig::SegmentPair& pair : body.pairs) {
    const rig::Segment& s = body.segments[pair.a];
    const rig::Segment& t = body.segments[pair.b];
    const int lca = lowest_common_ancestor(skeleton, s.joint, t.joint);
    for (const rig::Segment* seg : {&s, &t}) {
      for (int j = seg->joint; j != lca && j >= 0; j = skeleton.joint(j).parent) {
        joints_.push_back(j);
        // A point of the capsule's axis lies at most this far from joint j's origin.
        levers_.push_back(chain_length(skeleton, j, seg->joint) + seg->end.norm());
      }
    }
    offsets_.push_back(static_cast<int>(joints_.size()));
  }
}

double ClearanceBound::pair_bound(int p, const std::vector<double>& turn) const {
  double b = 0.0;
  for (int i = offsets_[p]; i < offsets_[p + 1]; ++i) b += turn[joints_[i]] * levers_[i];
  return b;
}

void ClearanceBound::pair_bounds(const std::vector<double>& turn, std::vector<double>& bounds) const {
  const int pairs = pair_count();
  bounds.resize(pairs);
  const int* joints = joints_.data();
  const double* levers = levers_.data();
  for (int p = 0; p < pairs; ++p) {
    double b = 0.0;
    for (int i = offsets_[p]; i < offsets_[p + 1]; ++i) b += turn[joints[i]] * levers[i];
    bounds[p] = b;
  }
}

std::vector<double> turn_of_step(const rig::Skeleton& skeleton, const VecX& dq) {
  std::vector<double> turn;
  turn_of_step(skeleton, dq, turn);
  return turn;
}

void turn_of_step(const rig::Skeleton& skeleton, const VecX& dq, std::vector<double>& turn) {
  turn.resize(skeleton.joint_count());
  for (int j = 0; j < skeleton.joint_count(); ++j)
    turn[j] = std::abs(dq[3 * j]) + std::abs(dq[3 * j + 1]) + std::abs(dq[3 * j + 2]);
}

double certified_fraction(const ClearanceBound& bound, const rig::Skeleton& skeleton,
                          const std::vector<double>& clearances, const VecX& dq, double keep) {
  const std::vector<double> turn = turn_of_step(skeleton, dq);
  double s = 1.0;
  for (int p = 0; p < bound.pair_count(); ++p) {
    const double b = bound.pair_bound(p, turn);
    // Divide only for the pairs that shorten the step (few): room / b < s  <=>  room < s * b.
    const double room = std::max(0.0, keep * clearances[p]);
    if (b > 0.0 && room < s * b) s = std::min(s, room / b);
  }
  return s;
}

namespace {
// Pair p stays above `margin` along a straight motion of turn bound `turn` whose ends have clearances
// c0[p] and c1[p]: its clearance changes by at most B per unit of the motion, so it stays above
// (c0 + c1 - B) / 2. The one test both ends_certify and the bisection make.
bool ends_hold(const ClearanceBound& bound, int p, const std::vector<double>& turn, const std::vector<double>& c0,
               const std::vector<double>& c1, double margin) {
  return c0[p] + c1[p] - bound.pair_bound(p, turn) > 2.0 * margin;
}
}  // namespace

bool ends_certify(const ClearanceBound& bound, const std::vector<double>& turn, const std::vector<double>& c0,
                  const std::vector<double>& c1, double margin) {
  for (int p = 0; p < bound.pair_count(); ++p)
    if (!ends_hold(bound, p, turn, c0, c1, margin)) return false;
  return true;
}

namespace {

// Bisection of one interval [u0, u1] of a motion, given how to measure the listed pairs at a fraction u
// (posing it by coordinates or by rotations, as the motion is given) and how far each joint turns
// between two fractions.
struct Interval {
  std::function<EnergySample(const RepulsiveEnergy&, double, const std::vector<int>&, std::vector<double>&)>
      clearances_at;
  std::function<std::vector<double>(double, double)> turn_between;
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
  const ClearanceBound& bound;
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
  const std::vector<double> turn = search.iv.turn_between(u0, u1);
  std::vector<int> open;
  for (int p : pending)
    if (!ends_hold(search.bound, p, turn, c0, c1, search.margin)) open.push_back(p);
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

// Evaluates every key, then certifies each interval (make_interval(k) spans keys k and k + 1).
MotionCheck check_keys(const RepulsiveEnergy& energy, const ClearanceBound& bound, const rig::Body& body,
                       const std::vector<double>& times, double margin, const CheckBudget& budget,
                       const std::function<EnergySample(int, std::vector<double>&)>& evaluate_key,
                       const std::function<Interval(int)>& make_interval) {
  MotionCheck result;
  result.min_clearance = std::numeric_limits<double>::infinity();
  const std::vector<int> all = all_pairs(body);
  std::vector<double> prev, next;
  for (size_t k = 0; k < times.size(); ++k) {
    const EnergySample s = evaluate_key(static_cast<int>(k), next);
    note(result, s, times[k]);
    if (s.min_clearance <= margin) {
      mark_contact(result, s, times[k]);
      return result;
    }
    if (k > 0) {
      Interval iv = make_interval(static_cast<int>(k) - 1);
      iv.t0 = times[k - 1];
      iv.t1 = times[k];
      Search search{energy, bound, iv, margin, budget, 0, result};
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

Interval straight_interval(const rig::Skeleton& skeleton, const VecX& a, const VecX& b) {
  Interval iv;
  const VecX d = b - a;
  iv.clearances_at = [a, d](const RepulsiveEnergy& energy, double u, const std::vector<int>& pairs,
                            std::vector<double>& c) { return energy.clearances_of(a + u * d, pairs, c); };
  // Each joint's turn grows linearly along a straight step: worked out once, scaled per sub-interval.
  const std::vector<double> whole = turn_of_step(skeleton, d);
  iv.turn_between = [whole](double u0, double u1) {
    std::vector<double> turn(whole);
    for (double& t : turn) t *= std::abs(u1 - u0);
    return turn;
  };
  return iv;
}

}  // namespace

MotionChecker::MotionChecker(const rig::Skeleton& skeleton, const rig::Body& body)
    : skeleton_(skeleton), body_(body), energy_(skeleton, body), bound_(skeleton, body) {}

MotionCheck MotionChecker::check_keyed(const rig::KeyedMotion& motion, double margin, const CheckBudget& budget) const {
  const int n = skeleton_.joint_count();
  const bool hold = motion.interpolation == rig::KeyInterpolation::kStep;
  // Keys and instants are posed by their quaternions, as players pose them: no Euler angles between.
  auto evaluate_key = [&](int k, std::vector<double>& c) { return energy_.evaluate_rotations(motion.rotation[k], &c); };
  auto make_interval = [&](int k) {
    const auto slerp = std::make_shared<const KeySlerp>(motion.rotation[k], motion.rotation[hold ? k : k + 1]);
    Interval iv;
    iv.clearances_at = [slerp](const RepulsiveEnergy& energy, double u, const std::vector<int>& pairs,
                               std::vector<double>& c) { return energy.clearances_of_rotations(slerp->at(u), pairs, c); };
    iv.turn_between = [slerp, n](double u0, double u1) {
      std::vector<double> turn(n);
      for (int j = 0; j < n; ++j) turn[j] = std::abs(u1 - u0) * slerp->angle(j);
      return turn;
    };
    return iv;
  };
  return check_keys(energy_, bound_, body_, motion.times, margin, budget, evaluate_key, make_interval);
}

MotionCheck MotionChecker::check_path(const std::vector<VecX>& path, double margin, const CheckBudget& budget) const {
  std::vector<double> times(path.size());
  for (size_t k = 0; k < path.size(); ++k) times[k] = static_cast<double>(k);
  auto evaluate_key = [&](int k, std::vector<double>& c) { return energy_.evaluate(path[k], &c); };
  auto make_interval = [&](int k) { return straight_interval(skeleton_, path[k], path[k + 1]); };
  return check_keys(energy_, bound_, body_, times, margin, budget, evaluate_key, make_interval);
}

bool MotionChecker::step_clear(const VecX& a, const std::vector<double>& clearance_a, const VecX& b,
                               const std::vector<double>& clearance_b, double margin) const {
  MotionCheck result;
  result.min_clearance = std::numeric_limits<double>::infinity();
  const Interval iv = straight_interval(skeleton_, a, b);
  const CheckBudget budget;
  Search search{energy_, bound_, iv, margin, budget, 0, result};
  return bisect(search, 0.0, 1.0, clearance_a, clearance_b, all_pairs(body_));
}

double certified_step(const RepulsiveEnergy& energy, const MotionChecker& checker, const rig::Skeleton& skeleton,
                      const VecX& q, const std::vector<double>& clearances, double energy_at_q, const VecX& dq,
                      double keep, StepEnd& end, LookAhead& look) {
  const double safe = certified_fraction(checker.bound(), skeleton, clearances, dq, keep);
  const double grown = std::min(look.most, 2.0 * look.factor);
  if (safe < 1.0 && look.factor >= 2.0) {
    const double reach = std::min(1.0, look.factor * safe);
    end.q = q + reach * dq;
    end.sample = energy.evaluate_with_gradient(end.q, end.gradient, &end.clearances);
    bool kept = end.sample.min_clearance > 0.0 && end.sample.energy <= energy_at_q;
    for (size_t p = 0; p < clearances.size() && kept; ++p) kept = end.clearances[p] >= (1.0 - keep) * clearances[p];
    if (kept && checker.step_clear(q, clearances, end.q, end.clearances, 0.0)) {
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

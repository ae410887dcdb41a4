#include "solver/clearance_bound.h"

#include <algorithm>
#include <cmath>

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
  for (const rig::Segment& segment : body.segments) {
    chain_offsets_.push_back(static_cast<int>(joints_.size()));
    for (int j = segment.joint; j >= 0; j = skeleton.joint(j).parent) {
      joints_.push_back(j);
      // A point of the capsule's axis lies at most this far from joint j's origin.
      levers_.push_back(chain_length(skeleton, j, segment.joint) + segment.end.norm());
    }
  }
  chain_offsets_.push_back(static_cast<int>(joints_.size()));
  for (const rig::SegmentPair& pair : body.pairs) {
    const int lca = lowest_common_ancestor(skeleton, body.segments[pair.a].joint, body.segments[pair.b].joint);
    auto links_below = [&](int segment) {
      int links = 0;
      for (int j = body.segments[segment].joint; j != lca && j >= 0; j = skeleton.joint(j).parent) ++links;
      return links;
    };
    pairs_.push_back({pair.a, links_below(pair.a), pair.b, links_below(pair.b)});
  }
  const int zero = static_cast<int>(joints_.size());  // running_'s last slot, kept 0
  std::vector<LinkSum> sums;
  for (int p = 0; p < pair_count(); ++p) {
    const PairChains& c = pairs_[p];
    sums.push_back({p, c.links_a > 0 ? chain_offsets_[c.a] + c.links_a - 1 : zero, chain_offsets_[c.b], c.links_b});
  }
  std::stable_sort(sums.begin(), sums.end(), [](const LinkSum& x, const LinkSum& y) { return x.links < y.links; });
  for (size_t k = 0; k < sums.size();) {
    size_t end = k;
    while (end < sums.size() && sums[end].links == sums[k].links) ++end;
    const size_t in_quads = k + (end - k) / 4 * 4;
    quads_.insert(quads_.end(), sums.begin() + k, sums.begin() + in_quads);
    singles_.insert(singles_.end(), sums.begin() + in_quads, sums.begin() + end);
    k = end;
  }
}

double ClearanceBound::pair_bound(int p, const std::vector<double>& turn) const {
  const PairChains& c = pairs_[p];
  double b = 0.0;
  for (int i = chain_offsets_[c.a]; i < chain_offsets_[c.a] + c.links_a; ++i) b += turn[joints_[i]] * levers_[i];
  for (int i = chain_offsets_[c.b]; i < chain_offsets_[c.b] + c.links_b; ++i) b += turn[joints_[i]] * levers_[i];
  return b;
}

void ClearanceBound::pair_bounds(const std::vector<double>& turn, std::vector<double>& bounds) const {
  // Every link's term and running sum once, then per pair one running sum and its second segment's
  // terms: no chain is multiplied out once per pair.
  terms_.resize(joints_.size());
  running_.resize(joints_.size() + 1);
  const int segments = static_cast<int>(chain_offsets_.size()) - 1;
  for (int s = 0; s < segments; ++s) {
    double sum = 0.0;
    for (int i = chain_offsets_[s]; i < chain_offsets_[s + 1]; ++i) {
      terms_[i] = turn[joints_[i]] * levers_[i];
      running_[i] = sum += terms_[i];
    }
  }
  running_.back() = 0.0;  // the start of a pair whose first segment has no link below the ancestor
  bounds.resize(pairs_.size());
  const double* terms = terms_.data();
  const double* running = running_.data();
  // Four pairs whose second segments have as many links at a time: four independent chains of
  // additions in flight instead of one (each pair's additions, and so its bits, as before).
  for (size_t k = 0; k < quads_.size(); k += 4) {
    const LinkSum* g = &quads_[k];
    double b0 = running[g[0].start], b1 = running[g[1].start], b2 = running[g[2].start], b3 = running[g[3].start];
    for (int i = 0; i < g[0].links; ++i) {
      b0 += terms[g[0].first + i];
      b1 += terms[g[1].first + i];
      b2 += terms[g[2].first + i];
      b3 += terms[g[3].first + i];
    }
    bounds[g[0].pair] = b0;
    bounds[g[1].pair] = b1;
    bounds[g[2].pair] = b2;
    bounds[g[3].pair] = b3;
  }
  for (const LinkSum& single : singles_) {
    double b = running[single.start];
    for (int i = 0; i < single.links; ++i) b += terms[single.first + i];
    bounds[single.pair] = b;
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
  std::vector<double> bounds;
  bound.pair_bounds(turn_of_step(skeleton, dq), bounds);
  return certified_fraction(bounds, clearances, keep);
}

double certified_fraction(const std::vector<double>& step_bounds, const std::vector<double>& clearances, double keep) {
  double s = 1.0;
  for (size_t p = 0; p < step_bounds.size(); ++p) {
    const double b = step_bounds[p];
    // Divide only for the pairs that shorten the step (few): room / b < s  <=>  room < s * b.
    const double room = std::max(0.0, keep * clearances[p]);
    if (b > 0.0 && room < s * b) s = std::min(s, room / b);
  }
  return s;
}

bool ends_certify(const ClearanceBound& bound, const std::vector<double>& turn, const std::vector<double>& c0,
                  const std::vector<double>& c1, double margin) {
  for (int p = 0; p < bound.pair_count(); ++p)
    if (!ends_hold(c0[p], c1[p], bound.pair_bound(p, turn), margin)) return false;
  return true;
}

}  // namespace untangle::solver

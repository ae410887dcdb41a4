#include "runtime/pose_tools.h"

#include <algorithm>
#include <limits>

namespace untangle::runtime {

namespace {

// #joints: how many leaves each joint's subtree holds. A joint above two or more leaves is trunk.
std::vector<int> leaf_counts(const rig::Skeleton& skeleton) {
  const int n = skeleton.joint_count();
  std::vector<int> leaves(n, 0), children(n, 0);
  for (int j = 1; j < n; ++j) ++children[skeleton.joint(j).parent];
  for (int j = n - 1; j >= 0; --j) {  // children come after parents
    if (children[j] == 0) leaves[j] = 1;
    if (j > 0) leaves[skeleton.joint(j).parent] += leaves[j];
  }
  return leaves;
}

// The joints whose rotation changes how segments carried by joints a and b sit relative to each
// other: those on the tree path between them, below their common ancestor. A pair is a limb pair
// when one of them is a limb joint (above a single leaf).
bool changed_by_a_limb(const rig::Skeleton& skeleton, const std::vector<int>& leaves, int a, int b) {
  auto depth = [&](int j) {
    int d = 0;
    for (; j > 0; j = skeleton.joint(j).parent) ++d;
    return d;
  };
  int da = depth(a), db = depth(b);
  bool limb = false;
  while (a != b) {
    int& deeper = da >= db ? a : b;
    int& d = da >= db ? da : db;
    limb = limb || leaves[deeper] < 2;
    deeper = skeleton.joint(deeper).parent;
    --d;
  }
  return limb;
}

}  // namespace

PoseTools::PoseTools(const rig::Skeleton& skeleton, const rig::Body& body)
    : skeleton_(skeleton), body_(body), dragger_(skeleton, body), energy_(skeleton, body) {
  const std::vector<int> leaves = leaf_counts(skeleton);
  for (const rig::SegmentPair& p : body.pairs)
    limb_pair_.push_back(changed_by_a_limb(skeleton, leaves, body.segments[p.a].joint, body.segments[p.b].joint));
}

DragResult PoseTools::drag(const VecX& q, int joint, const Vec3& target, const std::vector<rig::Pin>& pins,
                           const DragOptions& options) const {
  return dragger_.drag(q, joint, target, pins, options);
}

DragResult PoseTools::turn(const VecX& q, int k, double radians, const DragOptions& options) const {
  return dragger_.turn(q, k, radians, options);
}

PoseReading PoseTools::read(const VecX& q) const {
  std::vector<double> c;
  const solver::EnergySample s = energy_.evaluate(q, &c);
  PoseReading r{s.energy, s.min_clearance, s.closest_pair, -1, std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (limb_pair_[i] && c[i] < r.limb_clearance) {
      r.limb_clearance = c[i];
      r.closest_limb_pair = int(i);
    }
  }
  return r;
}

std::pair<int, double> PoseTools::closest_to(const VecX& q, int joint) const {
  std::pair<int, double> best{-1, std::numeric_limits<double>::infinity()};
  const int n = skeleton_.joint_count();
  if (joint < 0 || joint >= n) return best;
  std::vector<bool> below(n, false);  // children come after parents
  below[joint] = true;
  for (int j = joint + 1; j < n; ++j) below[j] = below[skeleton_.joint(j).parent];
  const std::vector<double> c = clearances(q);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const bool a = below[body_.segments[body_.pairs[i].a].joint], b = below[body_.segments[body_.pairs[i].b].joint];
    if (a != b && c[i] < best.second) best = {int(i), c[i]};
  }
  return best;
}

std::vector<int> PoseTools::touching_pairs(const VecX& q, double margin) const {
  const std::vector<double> c = clearances(q);
  std::vector<int> pairs;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i] <= margin) pairs.push_back(int(i));
  std::sort(pairs.begin(), pairs.end(), [&](int a, int b) { return c[a] < c[b]; });
  return pairs;
}

std::string PoseTools::pair_name(int pair) const {
  if (pair < 0 || pair >= int(body_.pairs.size())) return "no pair";
  return body_.segments[body_.pairs[pair].a].name + " and " + body_.segments[body_.pairs[pair].b].name;
}

std::vector<double> PoseTools::clearances(const VecX& q) const {
  std::vector<double> c;
  energy_.evaluate(q, &c);
  return c;
}

}  // namespace untangle::runtime

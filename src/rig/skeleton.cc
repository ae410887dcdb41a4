#include "rig/skeleton.h"

#include <cassert>

namespace untangle::rig {

Skeleton::Skeleton(std::vector<Joint> joints, const Eigen::Isometry3d& root_frame)
    : joints_(std::move(joints)), root_frame_(root_frame) {
  const int n = joint_count();
  children_.assign(n, {});
  free_.assign(3 * n, 0);
  lower_.resize(3 * n);
  upper_.resize(3 * n);
  turned_axes_.assign(n, false);
  for (int j = 0; j < n; ++j) {
    const int p = joints_[j].parent;
    assert((j == 0) == (p < 0) && "the root must come first and be the only joint without parent");
    assert(p < j && "joints must be in topological order");
    if (p >= 0) children_[p].push_back(j);
    turned_axes_[j] = !has_identity_axes(joints_[j]);
    for (int a = 0; a < 3; ++a) {
      lower_[3 * j + a] = joints_[j].limits[a].lo;
      upper_[3 * j + a] = joints_[j].limits[a].hi;
    }
    for (int a = 0; a < 3 && j > 0; ++a) {
      const bool moves = !joints_[j].fixed && !joints_[j].limits[a].locked();
      free_[3 * j + a] = moves ? 1 : 0;
      free_count_ += moves ? 1 : 0;
    }
  }
}

int Skeleton::find(const std::string& name) const {
  for (int j = 0; j < joint_count(); ++j)
    if (joints_[j].name == name) return j;
  return -1;
}

bool Skeleton::is_ancestor_or_self(int ancestor, int j) const {
  for (; j >= 0; j = joints_[j].parent)
    if (j == ancestor) return true;
  return false;
}

VecX clamp_to_limits(const Skeleton& s, const VecX& q) {
  VecX out = q;
  for (int k = 0; k < s.coordinate_count(); ++k)
    if (s.is_free(k)) out[k] = std::min(std::max(out[k], s.lower(k)), s.upper(k));
  return out;
}

}  // namespace untangle::rig

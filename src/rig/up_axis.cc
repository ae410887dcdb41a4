#include "rig/up_axis.h"

#include "rig/forward_kinematics.h"

namespace untangle::rig {

Vec3 up_axis(const Skeleton& skeleton) {
  const int n = skeleton.joint_count();
  int pelvis = 0;
  while (pelvis < n && skeleton.children(pelvis).size() == 1) pelvis = skeleton.children(pelvis).front();
  if (pelvis >= n || skeleton.children(pelvis).size() < 2) return Vec3::UnitY();
  // Joint counts and position sums of every subtree (joints are in topological order).
  const std::vector<Vec3> at = joint_positions(skeleton, rest_pose(skeleton));
  std::vector<int> count(n, 1);
  std::vector<Vec3> sum(at.begin(), at.end());
  for (int j = n - 1; j > 0; --j) {
    const int parent = skeleton.joint(j).parent;
    count[parent] += count[j];
    sum[parent] += sum[j];
  }
  int trunk = skeleton.children(pelvis).front();
  for (const int c : skeleton.children(pelvis))
    if (count[c] > count[trunk]) trunk = c;
  const Vec3 toward = sum[trunk] / count[trunk] - at[pelvis];
  Eigen::Index axis = 0;
  toward.cwiseAbs().maxCoeff(&axis);
  if (toward[axis] == 0.0) return Vec3::UnitY();
  Vec3 up = Vec3::Zero();
  up[axis] = toward[axis] > 0.0 ? 1.0 : -1.0;
  return up;
}

}  // namespace untangle::rig

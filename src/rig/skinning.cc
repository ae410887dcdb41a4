#include "rig/skinning.h"

#include "rig/forward_kinematics.h"

namespace untangle::rig {

std::vector<Vec3> skin_vertices(const Skeleton& skeleton, const SkinMesh& skin, const VecX& q) {
  JointFrames rest, now;
  forward_kinematics(skeleton, rest_pose(skeleton), rest);
  forward_kinematics(skeleton, q, now);
  std::vector<Eigen::Isometry3d> blend(skeleton.joint_count());
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    Eigen::Isometry3d from = Eigen::Isometry3d::Identity(), to = Eigen::Isometry3d::Identity();
    from.linear() = rest.rotation[j];
    from.translation() = rest.position[j];
    to.linear() = now.rotation[j];
    to.translation() = now.position[j];
    blend[j] = to * from.inverse();
  }
  std::vector<Vec3> out(skin.positions.size(), Vec3::Zero());
  for (size_t v = 0; v < skin.positions.size(); ++v)
    for (int k = 0; k < 4; ++k)
      if (skin.weights[v][k] > 0.0) out[v] += skin.weights[v][k] * (blend[skin.joints[v][k]] * skin.positions[v]);
  return out;
}

}  // namespace untangle::rig

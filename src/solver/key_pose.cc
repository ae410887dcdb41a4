#include "solver/key_pose.h"

#include "rig/forward_kinematics.h"

namespace untangle::solver {

VecX pose_from_rotations(const rig::Skeleton& skeleton, const std::vector<Quat>& local) {
  VecX q(skeleton.coordinate_count());
  for (int j = 0; j < skeleton.joint_count(); ++j)
    q.segment<3>(3 * j) = rig::coordinates_from_local_rotation(skeleton.joint(j), local[j]);
  return q;
}

}  // namespace untangle::solver

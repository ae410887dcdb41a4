#include "rig/motion.h"

#include "rig/forward_kinematics.h"
#include "rig/skeleton.h"

namespace untangle::rig {

KeyedMotion keyed_from_motion(const Skeleton& skeleton, const Motion& motion) {
  KeyedMotion keys;
  for (size_t k = 0; k < motion.frames.size(); ++k) {
    keys.times.push_back(static_cast<double>(k) / motion.fps);
    std::vector<Quat> local(skeleton.joint_count());
    for (int j = 0; j < skeleton.joint_count(); ++j)
      local[j] = local_rotation(skeleton.joint(j), motion.frames[k].segment<3>(3 * j));
    keys.rotation.push_back(std::move(local));
  }
  return keys;
}

}  // namespace untangle::rig

#include "mesh/character_model.h"

namespace untangle::mesh {

std::vector<Vec3> rest_positions(const std::vector<rig::Joint>& joints) {
  std::vector<Vec3> p(joints.size());
  std::vector<Mat3> r(joints.size());
  for (size_t j = 0; j < joints.size(); ++j) {
    const int parent = joints[j].parent;
    if (parent < 0) {
      p[j] = joints[j].offset;
      r[j] = joints[j].rest.toRotationMatrix();
    } else {
      p[j] = p[parent] + r[parent] * joints[j].offset;
      r[j] = r[parent] * joints[j].rest.toRotationMatrix();
    }
  }
  return p;
}

}  // namespace untangle::mesh

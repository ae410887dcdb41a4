#include "mesh/humanoid.h"

#include <string>

namespace untangle::mesh {

namespace {

struct JointSpec {
  const char* name;
  const char* parent;
  double x, y, z;       // offset from the parent, metres
  double radius;        // capsule of the segment parent -> this joint (< 0: none, the root)
  double lim[3][2];     // degrees, x y z
};

// Ranges follow common clinical ranges of motion, reduced where a capsule body would otherwise
// fold into itself (the hand and foot are single links, so their twist is locked).
const JointSpec kSpecs[] = {
    {"Hips", "", 0.0, 1.0, 0.0, -1.0, {{0, 0}, {0, 0}, {0, 0}}},
    {"Spine", "Hips", 0.0, 0.1, 0.0, 0.11, {{-30, 60}, {-30, 30}, {-30, 30}}},
    {"Chest", "Spine", 0.0, 0.2, 0.0, 0.12, {{-20, 40}, {-30, 30}, {-20, 20}}},
    {"Neck", "Chest", 0.0, 0.2, 0.0, 0.06, {{-30, 50}, {-60, 60}, {-30, 30}}},
    {"Head", "Neck", 0.0, 0.1, 0.0, 0.05, {{-30, 40}, {-30, 30}, {-20, 20}}},
    {"HeadEnd", "Head", 0.0, 0.2, 0.0, 0.1, {{0, 0}, {0, 0}, {0, 0}}},
    {"LeftArm", "Chest", 0.19, 0.17, 0.0, 0.05, {{-90, 90}, {-130, 45}, {-95, 100}}},
    {"LeftForeArm", "LeftArm", 0.28, 0.0, 0.0, 0.045, {{-90, 90}, {-150, 0}, {0, 0}}},
    {"LeftHand", "LeftForeArm", 0.26, 0.0, 0.0, 0.04, {{0, 0}, {-70, 70}, {-40, 40}}},
    {"LeftHandEnd", "LeftHand", 0.17, 0.0, 0.0, 0.035, {{0, 0}, {0, 0}, {0, 0}}},
    {"RightArm", "Chest", -0.19, 0.17, 0.0, 0.05, {{-90, 90}, {-45, 130}, {-100, 95}}},
    {"RightForeArm", "RightArm", -0.28, 0.0, 0.0, 0.045, {{-90, 90}, {0, 150}, {0, 0}}},
    {"RightHand", "RightForeArm", -0.26, 0.0, 0.0, 0.04, {{0, 0}, {-70, 70}, {-40, 40}}},
    {"RightHandEnd", "RightHand", -0.17, 0.0, 0.0, 0.035, {{0, 0}, {0, 0}, {0, 0}}},
    {"LeftUpLeg", "Hips", 0.1, -0.05, 0.0, 0.07, {{-140, 30}, {-60, 60}, {-30, 80}}},
    {"LeftLeg", "LeftUpLeg", 0.0, -0.43, 0.0, 0.07, {{0, 150}, {0, 0}, {0, 0}}},
    {"LeftFoot", "LeftLeg", 0.0, -0.42, 0.0, 0.055, {{-45, 30}, {0, 0}, {-30, 30}}},
    {"LeftToeEnd", "LeftFoot", 0.0, -0.06, 0.16, 0.045, {{0, 0}, {0, 0}, {0, 0}}},
    {"RightUpLeg", "Hips", -0.1, -0.05, 0.0, 0.07, {{-140, 30}, {-60, 60}, {-80, 30}}},
    {"RightLeg", "RightUpLeg", 0.0, -0.43, 0.0, 0.07, {{0, 150}, {0, 0}, {0, 0}}},
    {"RightFoot", "RightLeg", 0.0, -0.42, 0.0, 0.055, {{-45, 30}, {0, 0}, {-30, 30}}},
    {"RightToeEnd", "RightFoot", 0.0, -0.06, 0.16, 0.045, {{0, 0}, {0, 0}, {0, 0}}},
};

}  // namespace

std::vector<rig::Joint> humanoid_joints() {
  std::vector<rig::Joint> joints;
  for (const JointSpec& s : kSpecs) {
    rig::Joint j;
    j.name = s.name;
    for (int k = 0; k < static_cast<int>(joints.size()); ++k)
      if (joints[k].name == s.parent) j.parent = k;
    j.offset = Vec3(s.x, s.y, s.z);
    j.radius = s.radius;
    j.has_limits = true;
    for (int a = 0; a < 3; ++a) {
      j.limits[a].lo = s.lim[a][0] * kDegToRad;
      j.limits[a].hi = s.lim[a][1] * kDegToRad;
    }
    joints.push_back(j);
  }
  return joints;
}

}  // namespace untangle::mesh

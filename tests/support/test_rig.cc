#include "support/test_rig.h"

#include "solver/energy.h"

namespace untangle::testing {

namespace {
struct JointSpec {
  const char* name;
  const char* parent;
  double x, y, z, radius;
  double limits[6];  // degrees: xlo xhi ylo yhi zlo zhi
};

// The benchmark rig's layout (y up, metres, left = +x).
const JointSpec kJoints[] = {
    {"Hips", "", 0, 1, 0, -1, {0, 0, 0, 0, 0, 0}},
    {"Spine", "Hips", 0, 0.1, 0, 0.11, {-30, 60, -30, 30, -30, 30}},
    {"Chest", "Spine", 0, 0.2, 0, 0.12, {-20, 40, -30, 30, -20, 20}},
    {"Neck", "Chest", 0, 0.2, 0, 0.06, {-30, 50, -60, 60, -30, 30}},
    {"Head", "Neck", 0, 0.1, 0, 0.05, {-30, 40, -30, 30, -20, 20}},
    {"HeadEnd", "Head", 0, 0.2, 0, 0.1, {0, 0, 0, 0, 0, 0}},
    {"LeftArm", "Chest", 0.19, 0.17, 0, 0.05, {-90, 90, -130, 45, -95, 100}},
    {"LeftForeArm", "LeftArm", 0.28, 0, 0, 0.045, {-90, 90, -150, 0, 0, 0}},
    {"LeftHand", "LeftForeArm", 0.26, 0, 0, 0.04, {0, 0, -70, 70, -40, 40}},
    {"LeftHandEnd", "LeftHand", 0.17, 0, 0, 0.035, {0, 0, 0, 0, 0, 0}},
    {"RightArm", "Chest", -0.19, 0.17, 0, 0.05, {-90, 90, -45, 130, -100, 95}},
    {"RightForeArm", "RightArm", -0.28, 0, 0, 0.045, {-90, 90, 0, 150, 0, 0}},
    {"RightHand", "RightForeArm", -0.26, 0, 0, 0.04, {0, 0, -70, 70, -40, 40}},
    {"RightHandEnd", "RightHand", -0.17, 0, 0, 0.035, {0, 0, 0, 0, 0, 0}},
    {"LeftUpLeg", "Hips", 0.1, -0.05, 0, 0.07, {-140, 30, -60, 60, -30, 80}},
    {"LeftLeg", "LeftUpLeg", 0, -0.43, 0, 0.07, {0, 150, 0, 0, 0, 0}},
    {"LeftFoot", "LeftLeg", 0, -0.42, 0, 0.055, {-45, 30, 0, 0, -30, 30}},
    {"LeftToeEnd", "LeftFoot", 0, -0.06, 0.16, 0.045, {0, 0, 0, 0, 0, 0}},
    {"RightUpLeg", "Hips", -0.1, -0.05, 0, 0.07, {-140, 30, -60, 60, -80, 30}},
    {"RightLeg", "RightUpLeg", 0, -0.43, 0, 0.07, {0, 150, 0, 0, 0, 0}},
    {"RightFoot", "RightLeg", 0, -0.42, 0, 0.055, {-45, 30, 0, 0, -30, 30}},
    {"RightToeEnd", "RightFoot", 0, -0.06, 0.16, 0.045, {0, 0, 0, 0, 0, 0}},
};
}  // namespace

rig::Skeleton make_humanoid() {
  std::vector<rig::Joint> joints;
  for (const JointSpec& spec : kJoints) {
    rig::Joint j;
    j.name = spec.name;
    for (size_t p = 0; p < joints.size(); ++p)
      if (joints[p].name == spec.parent) j.parent = static_cast<int>(p);
    j.offset = Vec3(spec.x, spec.y, spec.z);
    j.radius = spec.radius;
    j.has_limits = true;
    for (int a = 0; a < 3; ++a) {
      j.limits[a].lo = spec.limits[2 * a] * kDegToRad;
      j.limits[a].hi = spec.limits[2 * a + 1] * kDegToRad;
    }
    joints.push_back(j);
  }
  // The root is placed by its offset in a frame at the world origin.
  return rig::Skeleton(std::move(joints), Eigen::Isometry3d::Identity());
}

VecX random_clear_pose(const rig::Skeleton& skeleton, const rig::Body& body, std::mt19937& rng,
                       double min_clearance, double spread) {
  const solver::RepulsiveEnergy energy(skeleton, body);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (;;) {
    VecX q = rig::rest_pose(skeleton);
    for (int k = 0; k < skeleton.coordinate_count(); ++k) {
      if (!skeleton.is_free(k)) continue;
      const double mid = 0.5 * (skeleton.lower(k) + skeleton.upper(k));
      const double half = 0.5 * (skeleton.upper(k) - skeleton.lower(k)) * spread;
      q[k] = mid + (2.0 * unit(rng) - 1.0) * half;
    }
    if (energy.evaluate(q).min_clearance > min_clearance) return q;
  }
}

}  // namespace untangle::testing

#include "mesh/humanoid.h"

#include <string>
#include <utility>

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

// The fingered body, by parts: each entry is a joint, its parent, its offset and the radius of the
// segment into it; "*" in a name is Left or Right, and x offsets are mirrored for the right side.
struct FingeredSpec {
  const char* name;
  const char* parent;
  double x, y, z;
  double radius;
};
const FingeredSpec kTrunk[] = {
    {"Hips", "", 0.0, 1.0, 0.0, -1.0},           {"Spine", "Hips", 0.0, 0.1, 0.0, 0.11},
    {"Spine1", "Spine", 0.0, 0.12, 0.0, 0.12},   {"Spine2", "Spine1", 0.0, 0.14, 0.0, 0.12},
    {"Neck", "Spine2", 0.0, 0.14, 0.0, 0.06},    {"Head", "Neck", 0.0, 0.1, 0.0, 0.05},
    {"HeadTop_End", "Head", 0.0, 0.2, 0.0, 0.1},
};
// The shoulder takes the first 6 cm of the default character's 19 cm from the chest to the arm.
const FingeredSpec kArm[] = {
    {"*Shoulder", "Spine2", 0.06, 0.11, 0.0, 0.05}, {"*Arm", "*Shoulder", 0.13, 0.0, 0.0, 0.05},
    {"*ForeArm", "*Arm", 0.28, 0.0, 0.0, 0.045},    {"*Hand", "*ForeArm", 0.26, 0.0, 0.0, 0.04},
};
// The foot's 16 cm forward split at the ball into the toe bone and the toes.
const FingeredSpec kLeg[] = {
    {"*UpLeg", "Hips", 0.1, -0.05, 0.0, 0.07},        {"*Leg", "*UpLeg", 0.0, -0.43, 0.0, 0.07},
    {"*Foot", "*Leg", 0.0, -0.42, 0.0, 0.055},        {"*ToeBase", "*Foot", 0.0, -0.06, 0.12, 0.045},
    {"*Toe_End", "*ToeBase", 0.0, 0.0, 0.06, 0.04},
};

// A finger: the knuckle's place on the hand (the segment to it is the palm, carried by the hand)
// and the direction its three phalanges run, on the left hand.
struct FingerSpec {
  const char* name;
  Vec3 knuckle;
  Vec3 direction;
};
// Phalanx lengths (proximal, middle, distal) and radii; the palm's segments are as wide as the hand.
constexpr double kPhalanxLength[3] = {0.045, 0.035, 0.028};
constexpr double kPhalanxRadius[3] = {0.011, 0.010, 0.009};
constexpr double kPalmRadius = 0.035;

std::vector<FingerSpec> finger_specs() {
  // Knuckles across the palm's end 2.2 cm apart; the thumb nearer the wrist, turned forward.
  std::vector<FingerSpec> fingers = {{"Thumb", Vec3(0.03, -0.01, 0.04), Vec3(1.0, 0.0, 1.0).normalized()}};
  const char* names[] = {"Index", "Middle", "Ring", "Pinky"};
  for (int f = 0; f < 4; ++f) fingers.push_back({names[f], Vec3(0.09, 0.0, 0.033 - 0.022 * f), Vec3::UnitX()});
  return fingers;
}

class JointList {
 public:
  void add(const std::string& name, const std::string& parent, const Vec3& offset, double radius) {
    rig::Joint j;
    j.name = name;
    j.parent = parent.empty() ? -1 : index(parent);
    j.offset = offset;
    j.radius = radius;
    joints_.push_back(j);
  }
  void add(const FingeredSpec& s, const std::string& side) {
    const double mirror = side == "Right" ? -1.0 : 1.0;
    auto sided = [&](const char* n) {
      std::string text = n;
      return text.empty() || text[0] != '*' ? text : side + text.substr(1);
    };
    add(sided(s.name), sided(s.parent), Vec3(mirror * s.x, s.y, s.z), s.radius);
  }
  std::vector<rig::Joint> take() { return std::move(joints_); }

 private:
  int index(const std::string& name) const {
    for (size_t k = 0; k < joints_.size(); ++k)
      if (joints_[k].name == name) return static_cast<int>(k);
    return -1;
  }
  std::vector<rig::Joint> joints_;
};

}  // namespace

std::vector<rig::Joint> humanoid_joints_with_fingers() {
  JointList list;
  for (const FingeredSpec& s : kTrunk) list.add(s, "");
  for (const std::string side : {"Left", "Right"}) {
    const Vec3 mirror(side == "Right" ? -1.0 : 1.0, 1.0, 1.0);
    for (const FingeredSpec& s : kArm) list.add(s, side);
    for (const FingerSpec& f : finger_specs()) {
      const std::string finger = side + "Hand" + f.name;
      list.add(finger + "1", side + "Hand", mirror.cwiseProduct(f.knuckle), kPalmRadius);
      for (int k = 0; k < 3; ++k)
        list.add(finger + std::to_string(k + 2), finger + std::to_string(k + 1),
                 kPhalanxLength[k] * mirror.cwiseProduct(f.direction), kPhalanxRadius[k]);
    }
  }
  for (const std::string side : {"Left", "Right"})
    for (const FingeredSpec& s : kLeg) list.add(s, side);
  return list.take();
}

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

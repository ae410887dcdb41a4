#include "support/humanoid_rig.h"

#include <random>

namespace untangle::testing {

namespace {

using rig::BodyPart;
using rig::Side;

enum class Role {
  kRoot,
  kHips,
  kSpine,
  kChest,
  kUpperChest,
  kNeck,
  kHead,
  kHeadEnd,
  kClavicle,
  kUpperArm,
  kForearm,
  kHand,
  kHandEnd,
  kFinger,
  kFingerEnd,
  kThigh,
  kShin,
  kFoot,
  kToe,
  kToeEnd,
};

struct Spec {
  Role role;
  Side side;
  int digit;   // finger (0 index, 1 middle) for fingers, else 0
  int bone;    // phalanx 1..3 for fingers, else 0
  int parent;  // index into the spec list
  Vec3 p;      // world position at rest
};

const char* side_word(Side s, const char* left, const char* right) { return s == Side::kLeft ? left : right; }

std::string name_of(Naming naming, const Spec& s, int index) {
  const bool l = s.side == Side::kLeft;
  const std::string finger_mixamo = s.digit == 0 ? "Index" : "Middle";
  const std::string finger_lower = s.digit == 0 ? "index" : "middle";
  const std::string n = std::to_string(s.bone);
  switch (naming) {
    case Naming::kMixamo: {
      const std::string side = l ? "Left" : "Right";
      switch (s.role) {
        case Role::kHips:
          return "mixamorig:Hips";
        case Role::kSpine:
          return "mixamorig:Spine";
        case Role::kChest:
          return "mixamorig:Spine1";
        case Role::kUpperChest:
          return "mixamorig:Spine2";
        case Role::kNeck:
          return "mixamorig:Neck";
        case Role::kHead:
          return "mixamorig:Head";
        case Role::kHeadEnd:
          return "mixamorig:HeadTop_End";
        case Role::kClavicle:
          return "mixamorig:" + side + "Shoulder";
        case Role::kUpperArm:
          return "mixamorig:" + side + "Arm";
        case Role::kForearm:
          return "mixamorig:" + side + "ForeArm";
        case Role::kHand:
          return "mixamorig:" + side + "Hand";
        case Role::kHandEnd:
          return "mixamorig:" + side + "Hand_End";
        case Role::kFinger:
          return "mixamorig:" + side + "Hand" + finger_mixamo + n;
        case Role::kFingerEnd:
          return "mixamorig:" + side + "Hand" + finger_mixamo + "4";
        case Role::kThigh:
          return "mixamorig:" + side + "UpLeg";
        case Role::kShin:
          return "mixamorig:" + side + "Leg";
        case Role::kFoot:
          return "mixamorig:" + side + "Foot";
        case Role::kToe:
          return "mixamorig:" + side + "ToeBase";
        case Role::kToeEnd:
          return "mixamorig:" + side + "Toe_End";
        default:
          break;
      }
      break;
    }
    case Naming::kRigify: {
      const std::string side = l ? ".L" : ".R";
      switch (s.role) {
        case Role::kHips:
          return "DEF-spine";
        case Role::kSpine:
          return "DEF-spine.001";
        case Role::kChest:
          return "DEF-spine.002";
        case Role::kUpperChest:
          return "DEF-spine.003";
        case Role::kNeck:
          return "DEF-neck";
        case Role::kHead:
          return "DEF-head";
        case Role::kHeadEnd:
          return "DEF-head_end";
        case Role::kClavicle:
          return "DEF-shoulder" + side;
        case Role::kUpperArm:
          return "DEF-upper_arm" + side;
        case Role::kForearm:
          return "DEF-forearm" + side;
        case Role::kHand:
          return "DEF-hand" + side;
        case Role::kHandEnd:
          return "DEF-hand_end" + side;
        case Role::kFinger:
          return "DEF-f_" + finger_lower + ".0" + n + side;
        case Role::kFingerEnd:
          return "DEF-f_" + finger_lower + "_end" + side;
        case Role::kThigh:
          return "DEF-thigh" + side;
        case Role::kShin:
          return "DEF-shin" + side;
        case Role::kFoot:
          return "DEF-foot" + side;
        case Role::kToe:
          return "DEF-toe" + side;
        case Role::kToeEnd:
          return "DEF-toe_end" + side;
        default:
          break;
      }
      break;
    }
    case Naming::kUnreal: {
      const std::string side = l ? "_l" : "_r";
      switch (s.role) {
        case Role::kRoot:
          return "root";
        case Role::kHips:
          return "pelvis";
        case Role::kSpine:
          return "spine_01";
        case Role::kChest:
          return "spine_02";
        case Role::kUpperChest:
          return "spine_03";
        case Role::kNeck:
          return "neck_01";
        case Role::kHead:
          return "head";
        case Role::kHeadEnd:
          return "head_end";
        case Role::kClavicle:
          return "clavicle" + side;
        case Role::kUpperArm:
          return "upperarm" + side;
        case Role::kForearm:
          return "lowerarm" + side;
        case Role::kHand:
          return "hand" + side;
        case Role::kHandEnd:
          return "hand_end" + side;
        case Role::kFinger:
          return finger_lower + "_0" + n + side;
        case Role::kFingerEnd:
          return finger_lower + "_end" + side;
        case Role::kThigh:
          return "thigh" + side;
        case Role::kShin:
          return "calf" + side;
        case Role::kFoot:
          return "foot" + side;
        case Role::kToe:
          return "ball" + side;
        case Role::kToeEnd:
          return "ball_end" + side;
        default:
          break;
      }
      break;
    }
    case Naming::kVroid: {
      const std::string side = l ? "J_Bip_L_" : "J_Bip_R_";
      switch (s.role) {
        case Role::kHips:
          return "J_Bip_C_Hips";
        case Role::kSpine:
          return "J_Bip_C_Spine";
        case Role::kChest:
          return "J_Bip_C_Chest";
        case Role::kUpperChest:
          return "J_Bip_C_UpperChest";
        case Role::kNeck:
          return "J_Bip_C_Neck";
        case Role::kHead:
          return "J_Bip_C_Head";
        case Role::kHeadEnd:
          return "J_Adj_C_HeadTop";
        case Role::kClavicle:
          return side + "Shoulder";
        case Role::kUpperArm:
          return side + "UpperArm";
        case Role::kForearm:
          return side + "LowerArm";
        case Role::kHand:
          return side + "Hand";
        case Role::kHandEnd:
          return side + "Hand_end";
        case Role::kFinger:
          return side + finger_mixamo + n;
        case Role::kFingerEnd:
          return side + finger_mixamo + "3_end";
        case Role::kThigh:
          return side + "UpperLeg";
        case Role::kShin:
          return side + "LowerLeg";
        case Role::kFoot:
          return side + "Foot";
        case Role::kToe:
          return side + "ToeBase";
        case Role::kToeEnd:
          return side + "ToeBase_end";
        default:
          break;
      }
      break;
    }
    case Naming::kVrm: {
      const std::string side = l ? "left" : "right";
      const char* phalanx[] = {"", "Proximal", "Intermediate", "Distal"};
      const std::string finger = s.digit == 0 ? "Index" : "Middle";
      switch (s.role) {
        case Role::kHips:
          return "hips";
        case Role::kSpine:
          return "spine";
        case Role::kChest:
          return "chest";
        case Role::kUpperChest:
          return "upperChest";
        case Role::kNeck:
          return "neck";
        case Role::kHead:
          return "head";
        case Role::kHeadEnd:
          return "headEnd";
        case Role::kClavicle:
          return side + "Shoulder";
        case Role::kUpperArm:
          return side + "UpperArm";
        case Role::kForearm:
          return side + "LowerArm";
        case Role::kHand:
          return side + "Hand";
        case Role::kHandEnd:
          return side + "HandEnd";
        case Role::kFinger:
          return side + finger + phalanx[s.bone];
        case Role::kFingerEnd:
          return side + finger + "DistalEnd";
        case Role::kThigh:
          return side + "UpperLeg";
        case Role::kShin:
          return side + "LowerLeg";
        case Role::kFoot:
          return side + "Foot";
        case Role::kToe:
          return side + "Toes";
        case Role::kToeEnd:
          return side + "ToesEnd";
        default:
          break;
      }
      break;
    }
    case Naming::kPlain: {
      // Two spellings of the side in one rig, as hand-made rigs do.
      const std::string arm = side_word(s.side, "L_", "R_"), leg = side_word(s.side, "Left_", "Right_");
      switch (s.role) {
        case Role::kHips:
          return "Pelvis";
        case Role::kSpine:
          return "Spine";
        case Role::kChest:
          return "Chest";
        case Role::kUpperChest:
          return "UpperChest";
        case Role::kNeck:
          return "Neck";
        case Role::kHead:
          return "Head";
        case Role::kHeadEnd:
          return "Head_End";
        case Role::kClavicle:
          return arm + "Clavicle";
        case Role::kUpperArm:
          return arm + "UpperArm";
        case Role::kForearm:
          return arm + "Elbow";
        case Role::kHand:
          return arm + "Wrist";
        case Role::kHandEnd:
          return arm + "Wrist_End";
        case Role::kFinger:
          return arm + (s.digit == 0 ? "Index" : "Middle") + n;
        case Role::kFingerEnd:
          return arm + (s.digit == 0 ? "Index" : "Middle") + "_End";
        case Role::kThigh:
          return leg + "Hip";
        case Role::kShin:
          return leg + "Knee";
        case Role::kFoot:
          return leg + "Ankle";
        case Role::kToe:
          return leg + "Toe";
        case Role::kToeEnd:
          return leg + "Toe_End";
        default:
          break;
      }
      break;
    }
    case Naming::kMeaningless:
      break;
  }
  return "bone" + std::to_string(index);
}

BodyPart expected_part(Role r) {
  switch (r) {
    case Role::kHips:
      return BodyPart::kPelvis;
    case Role::kSpine:
    case Role::kChest:
    case Role::kUpperChest:
      return BodyPart::kSpine;
    case Role::kNeck:
      return BodyPart::kNeck;
    case Role::kHead:
      return BodyPart::kHead;
    case Role::kClavicle:
      return BodyPart::kClavicle;
    case Role::kUpperArm:
      return BodyPart::kUpperArm;
    case Role::kForearm:
      return BodyPart::kForearm;
    case Role::kHand:
      return BodyPart::kHand;
    case Role::kFinger:
    case Role::kFingerEnd:
      return BodyPart::kFinger;
    case Role::kThigh:
      return BodyPart::kThigh;
    case Role::kShin:
      return BodyPart::kShin;
    case Role::kFoot:
      return BodyPart::kFoot;
    case Role::kToe:
      return BodyPart::kToe;
    default:
      return BodyPart::kOther;
  }
}

std::vector<Spec> layout(const HumanoidOptions& o) {
  std::vector<Spec> s;
  auto add = [&](Role role, Side side, int parent, const Vec3& p, int digit = 0, int bone = 0) {
    s.push_back({role, side, digit, bone, parent, p});
    return static_cast<int>(s.size()) - 1;
  };
  const bool ground_root = o.naming == Naming::kUnreal;  // Unreal's root bone on the floor
  const int root = ground_root ? add(Role::kRoot, Side::kCenter, -1, Vec3::Zero()) : -1;
  const int hips = add(Role::kHips, Side::kCenter, root, Vec3(0, 1.0, 0));
  const int spine = add(Role::kSpine, Side::kCenter, hips, Vec3(0, 1.1, 0));
  int chest = add(Role::kChest, Side::kCenter, spine, Vec3(0, o.upper_chest ? 1.22 : 1.3, 0));
  if (o.upper_chest) chest = add(Role::kUpperChest, Side::kCenter, chest, Vec3(0, 1.36, 0));
  const int neck = add(Role::kNeck, Side::kCenter, chest, Vec3(0, 1.5, 0));
  const int head = add(Role::kHead, Side::kCenter, neck, Vec3(0, 1.6, 0));
  add(Role::kHeadEnd, Side::kCenter, head, Vec3(0, 1.8, 0));
  for (Side side : {Side::kLeft, Side::kRight}) {
    const double x = side == Side::kLeft ? 1.0 : -1.0;
    const Vec3 shoulder(0.19 * x, 1.47, 0);
    // The arm runs out from the shoulder, straight (T) or 45 degrees down (A).
    const Vec3 along = o.a_pose ? Vec3(x * std::sqrt(0.5), -std::sqrt(0.5), 0) : Vec3(x, 0, 0);
    int up = chest;
    if (o.clavicles) up = add(Role::kClavicle, side, chest, Vec3(0.03 * x, 1.45, 0.01));
    const int upper = add(Role::kUpperArm, side, up, shoulder);
    const int fore = add(Role::kForearm, side, upper, shoulder + 0.28 * along);
    const int hand = add(Role::kHand, side, fore, shoulder + 0.54 * along);
    if (o.fingers) {
      for (int digit : {0, 1}) {
        const Vec3 spread = Vec3(0, 0, digit == 0 ? 0.03 : 0.0);
        int parent = hand;
        for (int bone = 1; bone <= 3; ++bone)
          parent =
              add(Role::kFinger, side, parent, shoulder + (0.54 + 0.08 + 0.035 * bone) * along + spread, digit, bone);
        add(Role::kFingerEnd, side, parent, shoulder + (0.54 + 0.08 + 0.035 * 4) * along + spread, digit, 4);
      }
    } else {
      add(Role::kHandEnd, side, hand, shoulder + 0.71 * along);
    }
    const int thigh = add(Role::kThigh, side, hips, Vec3(0.1 * x, 0.95, 0));
    const int shin = add(Role::kShin, side, thigh, Vec3(0.1 * x, 0.52, 0));
    const int foot = add(Role::kFoot, side, shin, Vec3(0.1 * x, 0.10, 0));
    if (o.toes) {
      const int toe = add(Role::kToe, side, foot, Vec3(0.1 * x, 0.04, 0.12));
      add(Role::kToeEnd, side, toe, Vec3(0.1 * x, 0.04, 0.17));
    } else {
      add(Role::kToeEnd, side, foot, Vec3(0.1 * x, 0.04, 0.16));
    }
  }
  return s;
}

// World rest rotation of a bone-aligned frame: +Y from the joint to its chain child (on from the
// parent at a leaf), +Z as near world +Z as that allows.
Mat3 bone_aligned(const std::vector<Spec>& s, int j) {
  int child = -1;
  for (int c = 0; c < static_cast<int>(s.size()); ++c) {
    if (s[c].parent != j) continue;
    const bool chain =
        s[c].side == s[j].side && s[c].role != Role::kClavicle && !(s[c].role == Role::kFinger && s[c].digit == 0);
    if (child < 0 || chain) child = c;
  }
  const Vec3 y = child >= 0 ? Vec3((s[child].p - s[j].p).normalized()) : Vec3((s[j].p - s[s[j].parent].p).normalized());
  Vec3 z = Vec3::UnitZ() - y.z() * y;
  if (z.norm() < 0.3) z = -Vec3::UnitY() - (-y.y()) * y;
  z.normalize();
  Mat3 m;
  m << y.cross(z), y, z;
  return m;
}

}  // namespace

HumanoidRig make_named_humanoid(const HumanoidOptions& o) {
  const std::vector<Spec> s = layout(o);
  const int n = static_cast<int>(s.size());
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> roll(-kPi, kPi);
  std::vector<Mat3> world(n, Mat3::Identity());
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  if (o.frames != RestFrames::kIdentity) {
    frame.translate(Vec3(0.3, 0.0, -0.2));
    frame.rotate(Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()));  // Blender's z-up armature in a y-up scene
    for (int j = 0; j < n; ++j) {
      world[j] = bone_aligned(s, j);
      if (o.frames == RestFrames::kBoneAlignedRolled) world[j] = world[j] * Eigen::AngleAxisd(roll(rng), Vec3::UnitY());
    }
  }
  HumanoidRig out;
  std::vector<rig::Joint> joints(n);
  for (int j = 0; j < n; ++j) {
    rig::Joint& joint = joints[j];
    joint.name = name_of(o.naming, s[j], j);
    joint.parent = s[j].parent;
    joint.radius = 0.04;
    if (joint.parent < 0) {
      joint.offset = frame.inverse() * s[j].p;
      joint.rest = Quat(frame.linear().transpose() * world[j]).normalized();
    } else {
      joint.offset = world[joint.parent].transpose() * (s[j].p - s[joint.parent].p);
      joint.rest = Quat(world[joint.parent].transpose() * world[j]).normalized();
    }
    bool leaf = true;
    for (const Spec& c : s) leaf = leaf && c.parent != j;
    out.part.push_back(expected_part(s[j].role));
    out.side.push_back(out.part.back() == BodyPart::kOther || s[j].role == Role::kHips ? Side::kCenter : s[j].side);
    out.leaf.push_back(leaf);
  }
  out.skeleton = rig::Skeleton(std::move(joints), frame);
  const char* const kSchemes[] = {"mixamo", "rigify", "unreal", "vrm", "vrm", "plain", "topology"};
  out.scheme = kSchemes[static_cast<int>(o.naming)];
  return out;
}

}  // namespace untangle::testing

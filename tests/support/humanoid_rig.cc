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
constexpr int kRoleCount = static_cast<int>(Role::kToeEnd) + 1;

struct Spec {
  Role role;
  Side side;
  int digit;   // finger (0 index, 1 middle) for fingers, else 0
  int bone;    // phalanx 1..3 for fingers, else 0
  int parent;  // index into the spec list
  Vec3 p;      // world position at rest
};

// Each scheme's name of every role (nullptr: the scheme has no such joint), as a pattern: {S} the
// side ({A} and {L}: the plain scheme's two spellings, for arms and legs), {F} / {f} the finger
// (Index, Middle / index, middle), {n} the phalanx number, {P} VRM's phalanx word.
struct SchemeNames {
  Naming naming;
  const char* left;
  const char* right;
  const char* names[kRoleCount];
};

const SchemeNames kSchemeNames[] = {
    {Naming::kMixamo,
     "Left",
     "Right",
     {nullptr,
      "mixamorig:Hips",
      "mixamorig:Spine",
      "mixamorig:Spine1",
      "mixamorig:Spine2",
      "mixamorig:Neck",
      "mixamorig:Head",
      "mixamorig:HeadTop_End",
      "mixamorig:{S}Shoulder",
      "mixamorig:{S}Arm",
      "mixamorig:{S}ForeArm",
      "mixamorig:{S}Hand",
      "mixamorig:{S}Hand_End",
      "mixamorig:{S}Hand{F}{n}",
      "mixamorig:{S}Hand{F}4",
      "mixamorig:{S}UpLeg",
      "mixamorig:{S}Leg",
      "mixamorig:{S}Foot",
      "mixamorig:{S}ToeBase",
      "mixamorig:{S}Toe_End"}},
    {Naming::kRigify, ".L", ".R", {nullptr,           "DEF-spine",         "DEF-spine.001",    "DEF-spine.002",
                                   "DEF-spine.003",   "DEF-neck",          "DEF-head",         "DEF-head_end",
                                   "DEF-shoulder{S}", "DEF-upper_arm{S}",  "DEF-forearm{S}",   "DEF-hand{S}",
                                   "DEF-hand_end{S}", "DEF-f_{f}.0{n}{S}", "DEF-f_{f}_end{S}", "DEF-thigh{S}",
                                   "DEF-shin{S}",     "DEF-foot{S}",       "DEF-toe{S}",       "DEF-toe_end{S}"}},
    {Naming::kUnreal, "_l", "_r", {"root",        "pelvis",  "spine_01",    "spine_02",    "spine_03",
                                   "neck_01",     "head",    "head_end",    "clavicle{S}", "upperarm{S}",
                                   "lowerarm{S}", "hand{S}", "hand_end{S}", "{f}_0{n}{S}", "{f}_end{S}",
                                   "thigh{S}",    "calf{S}", "foot{S}",     "ball{S}",     "ball_end{S}"}},
    {Naming::kVroid,
     "J_Bip_L_",
     "J_Bip_R_",
     {nullptr,        "J_Bip_C_Hips", "J_Bip_C_Spine",   "J_Bip_C_Chest", "J_Bip_C_UpperChest",
      "J_Bip_C_Neck", "J_Bip_C_Head", "J_Adj_C_HeadTop", "{S}Shoulder",   "{S}UpperArm",
      "{S}LowerArm",  "{S}Hand",      "{S}Hand_end",     "{S}{F}{n}",     "{S}{F}3_end",
      "{S}UpperLeg",  "{S}LowerLeg",  "{S}Foot",         "{S}ToeBase",    "{S}ToeBase_end"}},
    {Naming::kVrm, "left", "right", {nullptr,       "hips",        "spine",      "chest",       "upperChest",
                                     "neck",        "head",        "headEnd",    "{S}Shoulder", "{S}UpperArm",
                                     "{S}LowerArm", "{S}Hand",     "{S}HandEnd", "{S}{F}{P}",   "{S}{F}DistalEnd",
                                     "{S}UpperLeg", "{S}LowerLeg", "{S}Foot",    "{S}Toes",     "{S}ToesEnd"}},
    {Naming::kPlain, "L_", "R_", {nullptr,    "Pelvis",   "Spine",        "Chest",       "UpperChest",
                                  "Neck",     "Head",     "Head_End",     "{A}Clavicle", "{A}UpperArm",
                                  "{A}Elbow", "{A}Wrist", "{A}Wrist_End", "{A}{F}{n}",   "{A}{F}_End",
                                  "{L}Hip",   "{L}Knee",  "{L}Ankle",     "{L}Toe",      "{L}Toe_End"}},
};

std::string replace_all(std::string text, const std::string& token, const std::string& value) {
  for (size_t at = text.find(token); at != std::string::npos; at = text.find(token, at + value.size()))
    text.replace(at, token.size(), value);
  return text;
}

std::string name_of(Naming naming, const Spec& s, int index) {
  const bool l = s.side == Side::kLeft;
  const char* phalanx[] = {"", "Proximal", "Intermediate", "Distal"};
  for (const SchemeNames& scheme : kSchemeNames) {
    if (scheme.naming != naming) continue;
    const char* pattern = scheme.names[static_cast<int>(s.role)];
    if (!pattern) break;
    std::string name = pattern;
    name = replace_all(name, "{S}", l ? scheme.left : scheme.right);
    // Two spellings of the side in one rig, as hand-made rigs do.
    name = replace_all(name, "{A}", l ? "L_" : "R_");
    name = replace_all(name, "{L}", l ? "Left_" : "Right_");
    name = replace_all(name, "{F}", s.digit == 0 ? "Index" : "Middle");
    name = replace_all(name, "{f}", s.digit == 0 ? "index" : "middle");
    name = replace_all(name, "{n}", std::to_string(s.bone));
    name = replace_all(name, "{P}", phalanx[s.bone >= 0 && s.bone <= 3 ? s.bone : 0]);
    return name;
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

// apply_human_limits: anatomical coordinate frames and ranges of motion for recognised joints.
//
// Each joint's three coordinates become flexion (about bone x d: positive moves the bone toward
// its flexion direction d), abduction (positive moves it away from its neutral direction toward
// the abduction side) and twist (about the bone, from the joint to its main child). The
// directions come from the body axes, not from the file's rest frames, so the same world motion
// gets the same coordinates whatever frames and roll the exporter chose.
//
// The Euler order is Rz · Ry · Rx, locked at y = ±90°: the smallest range goes on y. For the
// shoulder that is the twist, which leaves abduction on z, the outermost turn: a T- or A-pose's
// rest abduction then shifts the abduction range exactly, and flexion from there is flexion.
#include "rig/human_limits.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "rig/euler.h"
#include "rig/forward_kinematics.h"

namespace untangle::rig {

namespace {

struct Range {
  double lo, hi;  // degrees
};

struct MotionRanges {
  Range flexion;    // toward the part's flexion direction
  Range abduction;  // away from neutral, toward the part's abduction side
  Range twist;      // about the bone
};

// Active ranges of motion of adults, degrees from the anatomical neutral pose (standing, arms
// hanging). Sources: AAOS "Joint Motion: Method of Measuring and Recording" (1965); Norkin & White,
// "Measurement of Joint Motion" (5th ed.); Kapandji, "The Physiology of the Joints". Where a rig joint
// stands for several anatomical ones (trunk, neck + head) the range is for the whole group and is
// split over its joints. Twists that only echo a neighbour's (hand, clavicle, fingers, toes) are locked.
// Each row: {flexion lo, hi}, {abduction lo, hi}, {twist lo, hi}; negative flexion is extension,
// negative abduction adduction.
// Trunk, hips to chest: flexion 60, extension 25, lateral bending 30, rotation 35 (thoracolumbar).
constexpr MotionRanges kTrunk = {{-25, 60}, {-30, 30}, {-35, 35}};
// Neck and head together (cervical spine and skull): the head's ±50 nod, ±40 tilt, ±70 turn.
constexpr MotionRanges kNeckAndHead = {{-50, 50}, {-40, 40}, {-70, 70}};
// Sternoclavicular: flexion = elevation 20 / depression 5, abduction = protraction/retraction 15;
// its axial rotation only echoes the shoulder's, so it is locked.
constexpr MotionRanges kClavicle = {{-5, 20}, {-15, 15}, {0, 0}};
// Glenohumeral + scapula: flexion 170, extension 50, abduction 170, adduction 30, rotation ±80.
constexpr MotionRanges kShoulder = {{-50, 170}, {-30, 170}, {-80, 80}};
// Elbow flexion 145, no hyperextension; the forearm's pronation/supination ±80 is its twist.
constexpr MotionRanges kElbow = {{0, 145}, {0, 0}, {-80, 80}};
// Wrist flexion/extension ±70; abduction = ulnar deviation 30 / radial 20; twist is the forearm's.
constexpr MotionRanges kWrist = {{-70, 70}, {-20, 30}, {0, 0}};
// Fingers: flexion 90, extension 10; a little spread at the knuckle only.
constexpr MotionRanges kFingerBase = {{-10, 90}, {-10, 10}, {0, 0}};
constexpr MotionRanges kFinger = {{-10, 90}, {0, 0}, {0, 0}};
// Hip flexion 120, extension 20, abduction 45, adduction 30, rotation ±40.
constexpr MotionRanges kHip = {{-20, 120}, {-30, 45}, {-40, 40}};
// Knee flexion 145 backward, no hyperextension; tibial rotation ±10.
constexpr MotionRanges kKnee = {{0, 145}, {0, 0}, {-10, 10}};
// Ankle dorsiflexion 20, plantarflexion 45; inversion/eversion ±20 is the twist about the foot;
// toe-in/out of the forefoot ±10.
constexpr MotionRanges kAnkle = {{-45, 20}, {-10, 10}, {-20, 20}};
// Toes (metatarsophalangeal): flexion (curling down) 40, extension 60.
constexpr MotionRanges kToe = {{-60, 40}, {0, 0}, {0, 0}};

// Trunk goal: no trunk joint turns more than this within its box, nor the whole chain together.
constexpr double kTrunkJointMaxDeg = 35.0;
constexpr double kTrunkChainMaxDeg = 75.0;
// Gimbal lock of Rz · Ry · Rx is at y = ±90°: y's range stays clear of it.
constexpr double kYMaxDeg = 85.0;

double width(const Range& r) { return r.hi - r.lo; }
Range shifted(const Range& r, double by_deg) { return {r.lo - by_deg, r.hi - by_deg}; }
Range scaled(const Range& r, double s) { return {r.lo * s, r.hi * s}; }
MotionRanges share(const MotionRanges& m, int joints) {
  const double s = 1.0 / std::max(1, joints);
  return {scaled(m.flexion, s), scaled(m.abduction, s), scaled(m.twist, s)};
}

// Signed angle (degrees) from `from` to `to` about `axis`, both projected onto the plane normal to
// it; 0 when either lies (nearly) along the axis and has no angle there.
double angle_about(const Vec3& axis, const Vec3& from, const Vec3& to) {
  const Vec3 u = from - from.dot(axis) * axis, v = to - to.dot(axis) * axis;
  if (u.norm() < 0.2 || v.norm() < 0.2) return 0.0;
  return std::atan2(u.cross(v).dot(axis), u.dot(v)) * kRadToDeg;
}

// Largest rotation angle (degrees) over a grid of the box (corners included).
double largest_turn(const std::array<Range, 3>& box) {
  constexpr int kSteps = 4;
  double largest = 0.0;
  for (int i = 0; i <= kSteps; ++i)
    for (int j = 0; j <= kSteps; ++j)
      for (int k = 0; k <= kSteps; ++k) {
        auto at = [](const Range& r, int t) { return (r.lo + (r.hi - r.lo) * t / kSteps) * kDegToRad; };
        const Quat e = euler_to_quat(Vec3(at(box[0], i), at(box[1], j), at(box[2], k)));
        largest = std::max(largest, rotation_angle_between(Quat::Identity(), e) * kRadToDeg);
      }
  return largest;
}

const char* joint_word(BodyPart part) {
  switch (part) {
    case BodyPart::kSpine:
      return "trunk";
    case BodyPart::kNeck:
      return "neck";
    case BodyPart::kHead:
      return "head";
    case BodyPart::kClavicle:
      return "clavicle";
    case BodyPart::kUpperArm:
      return "shoulder";
    case BodyPart::kForearm:
      return "elbow";
    case BodyPart::kHand:
      return "wrist";
    case BodyPart::kFinger:
      return "finger";
    case BodyPart::kThigh:
      return "hip";
    case BodyPart::kShin:
      return "knee";
    case BodyPart::kFoot:
      return "ankle";
    case BodyPart::kToe:
      return "toe";
    default:
      return "";
  }
}

// Rest geometry and labels shared by every joint's frame.
struct Body {
  const Skeleton& skeleton;
  const HumanoidLabels& labels;
  JointFrames rest;
  Vec3 up, forward, left;

  // The bone a joint turns: toward its child in the same chain (the one straightest on from the
  // parent when several, as the middle finger among fingers), else toward its farthest child (a
  // head's top rather than its eyes), else on from its parent.
  Vec3 bone(int j) const {
    const Vec3 in = incoming(j);
    int best = -1;
    double best_score = -1e9;
    for (int c : skeleton.children(j)) {
      const Vec3 v = rest.position[c] - rest.position[j];
      if (v.norm() < 1e-9) continue;
      const bool in_chain = labels.part[c] != BodyPart::kOther && labels.part[c] != BodyPart::kClavicle &&
                            labels.side[c] == labels.side[j];
      const double score = in_chain ? 10.0 + v.normalized().dot(in) : v.norm() - 10.0;
      if (score > best_score) {
        best = c;
        best_score = score;
      }
    }
    return best >= 0 ? Vec3((rest.position[best] - rest.position[j]).normalized()) : in;
  }
  Vec3 incoming(int j) const {
    const int p = skeleton.joint(j).parent;
    return p < 0 ? Vec3(up) : Vec3((rest.position[j] - rest.position[p]).stableNormalized());
  }
};

// World rest direction of the bone at neutral (n), of flexion (d) and of abduction (s), the ranges
// and which rest angles are measured (the others count the rest pose as neutral).
struct PartFrame {
  Vec3 n, d, s;
  MotionRanges ranges;
  bool measure_flexion = false, measure_abduction = false;
};

PartFrame part_frame(const Body& body, int j, const Vec3& b, int trunk_joints, int neck_joints) {
  const Vec3 u = body.up, f = body.forward;
  const Vec3 lateral = body.labels.side[j] == Side::kRight ? Vec3(-body.left) : body.left;
  // Palms face down in a T- or A-pose and inward with the arms hanging.
  Vec3 palm = -u - (-u).dot(b) * b;
  palm = palm.norm() > 0.3 ? Vec3(palm.normalized()) : Vec3(-lateral);
  const Vec3 in = body.incoming(j);
  switch (body.labels.part[j]) {
    case BodyPart::kSpine:
      return {u, f, body.left, share(kTrunk, trunk_joints)};
    case BodyPart::kNeck:
    case BodyPart::kHead:
      return {u, f, body.left, share(kNeckAndHead, neck_joints)};
    case BodyPart::kClavicle:
      return {lateral, u, f, kClavicle};
    case BodyPart::kUpperArm:
      return {-u, f, lateral, kShoulder, true, true};
    case BodyPart::kForearm:
      return {in, f, lateral, kElbow, true};
    case BodyPart::kHand:
      return {in, palm, -f, kWrist, true, true};
    case BodyPart::kFinger: {
      const int p = body.skeleton.joint(j).parent;
      return {in, palm, -f, body.labels.part[p] != BodyPart::kFinger ? kFingerBase : kFinger, true};
    }
    case BodyPart::kThigh:
      return {-u, f, lateral, kHip, true, true};
    case BodyPart::kShin:
      return {in, -f, lateral, kKnee, true};
    case BodyPart::kFoot:
      return {b, u, lateral, kAnkle};
    case BodyPart::kToe:
      return {b, -u, lateral, kToe};
    default:
      return {b, f, lateral, {}};
  }
}

// Sets joint.axes and joint.limits for an anatomical part. `budget_deg` > 0 caps the largest turn.
void set_anatomical_limits(const Body& body, int j, const PartFrame& pf, double budget_deg, Joint& joint) {
  const Vec3 b = body.bone(j);
  Vec3 flex = b.cross(pf.d);
  if (flex.norm() < 0.3) flex = pf.n.cross(pf.d) - pf.n.cross(pf.d).dot(b) * b;  // bone along d at rest
  flex = flex.norm() > 1e-6 ? Vec3(flex.normalized()) : b.unitOrthogonal();
  Vec3 abd = flex.cross(b);
  // Positive abduction carries the bone further from neutral, toward the abduction side.
  const Vec3 moved = abd.cross(b);
  if (b.dot(pf.n) * moved.dot(pf.s) - b.dot(pf.s) * moved.dot(pf.n) < 0.0) abd = -abd;

  struct Motion {
    Vec3 axis;
    Range range;
  };
  // The rest pose's own flexion and abduction shift the ranges, so that they stay anatomical.
  const double rest_flexion = pf.measure_flexion ? angle_about(flex, pf.n, b) : 0.0;
  const double rest_abduction = pf.measure_abduction ? angle_about(abd, pf.n, b) : 0.0;
  Motion m[3] = {{flex, shifted(pf.ranges.flexion, rest_flexion)},
                 {abd, shifted(pf.ranges.abduction, rest_abduction)},
                 {b, pf.ranges.twist}};
  for (Motion& motion : m) {  // the rest pose itself stays allowed, and angles stay angles
    motion.range.lo = std::clamp(std::min(motion.range.lo, 0.0), -179.0, 0.0);
    motion.range.hi = std::clamp(std::max(motion.range.hi, 0.0), 0.0, 179.0);
  }
  int y = 2;  // the smallest range on y, twist first among equals
  if (width(m[1].range) < width(m[y].range)) y = 1;
  if (width(m[0].range) < width(m[y].range)) y = 0;
  const int x = y == 0 ? 2 : 0, z = 3 - x - y;
  Mat3 world;
  world << m[x].axis, m[y].axis, m[z].axis;
  if (world.determinant() < 0.0) {  // keep the frame right-handed by turning the twist around
    m[2].axis = -m[2].axis;
    m[2].range = {-m[2].range.hi, -m[2].range.lo};
    world << m[x].axis, m[y].axis, m[z].axis;
  }
  std::array<Range, 3> box = {m[x].range, m[y].range, m[z].range};
  box[1] = {std::max(box[1].lo, -kYMaxDeg), std::min(box[1].hi, kYMaxDeg)};
  if (budget_deg > 0.0) {
    // Shrink the whole box until its largest turn fits the budget; the turn grows with the box.
    for (int pass = 0; pass < 50; ++pass) {
      const double turn = largest_turn(box);
      if (turn <= budget_deg) break;
      for (Range& r : box) r = scaled(r, std::min(0.999, budget_deg / turn));
    }
  }
  joint.axes = Quat(body.rest.rotation[j].transpose() * world).normalized();
  for (int a = 0; a < 3; ++a) joint.limits[a] = {box[a].lo * kDegToRad, box[a].hi * kDegToRad};
  joint.has_limits = true;
}

void lock(Joint& joint) {
  joint.limits = {AngleRange{0.0, 0.0}, AngleRange{0.0, 0.0}, AngleRange{0.0, 0.0}};
  joint.has_limits = true;
}

}  // namespace

std::vector<std::string> apply_human_limits(const Skeleton& skeleton, const HumanoidLabels& labels,
                                            std::vector<Joint>& joints) {
  joints = skeleton.joints();
  std::vector<std::string> report;
  const int n = skeleton.joint_count();
  const bool humanoid = !labels.scheme.empty() && static_cast<int>(labels.part.size()) == n;
  Body body{skeleton, labels, {}, labels.up.normalized(), labels.forward.normalized(), {}};
  body.left = body.up.cross(body.forward).normalized();
  forward_kinematics(skeleton, rest_pose(skeleton), body.rest);
  int trunk_joints = 0, neck_joints = 0;
  for (int j = 0; humanoid && j < n; ++j) {
    trunk_joints += labels.part[j] == BodyPart::kSpine ? 1 : 0;
    neck_joints += labels.part[j] == BodyPart::kNeck || labels.part[j] == BodyPart::kHead ? 1 : 0;
  }
  const double trunk_budget = std::min(kTrunkJointMaxDeg, kTrunkChainMaxDeg / std::max(1, trunk_joints));
  const std::string source = labels.scheme == "topology" ? "(topology)" : "(" + labels.scheme + " names)";
  for (int j = 0; j < n; ++j) {
    Joint& joint = joints[j];
    const std::string& name = joint.name;
    if (j == 0) {
      report.push_back(name + ": the root, left as it is (the solver never moves it)");
    } else if (joint.has_limits) {
      report.push_back(name + ": kept the file's extras.limits_deg");
    } else if (!humanoid) {
      report.push_back(name + ": left free (not a humanoid: " + labels.why_not + ")");
    } else if (labels.part[j] == BodyPart::kOther) {
      report.push_back(name + ": not recognised, left free");
    } else if (labels.part[j] == BodyPart::kLink) {
      lock(joint);
      report.push_back(name + ": locked (a helper bone inside a limb)");
    } else if (labels.part[j] == BodyPart::kPelvis) {
      lock(joint);
      report.push_back(name + ": locked (the pelvis: turning it would turn the whole body rigidly)");
    } else {
      const PartFrame pf = part_frame(body, j, body.bone(j), trunk_joints, neck_joints);
      const double budget = labels.part[j] == BodyPart::kSpine ? trunk_budget : 0.0;
      set_anatomical_limits(body, j, pf, budget, joint);
      report.push_back(name + ": " + joint_word(labels.part[j]) + " limits " + source);
    }
  }
  return report;
}

}  // namespace untangle::rig

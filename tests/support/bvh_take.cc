#include "support/bvh_take.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace untangle::test {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStepsPerSecond = 1.8;  // walking cadence (full gait cycles a second)
constexpr double kWalkSpeed = 0.5;       // metres a second
constexpr double kHipHeight = 0.95;
constexpr int kRampFrames = 13;          // the swing into and out of the belly

double deg(double d) { return d * kPi / 180.0; }
Quat rx(double d) { return Quat(Eigen::AngleAxisd(deg(d), Vec3::UnitX())); }
Quat ry(double d) { return Quat(Eigen::AngleAxisd(deg(d), Vec3::UnitY())); }
Quat rz(double d) { return Quat(Eigen::AngleAxisd(deg(d), Vec3::UnitZ())); }

// A z-up take is the y-up one turned so that +y goes to +z (and +z to -y).
Quat up_turn(const TakeOptions& options) { return options.z_up ? rx(90) : Quat::Identity(); }

int index_of(const std::vector<TakeJoint>& joints, const std::string& name) {
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].name == name) return static_cast<int>(j);
  return -1;
}

// 0 outside the hand's visit, 1 while it is held inside, eased between.
double through_weight(int f) {
  auto ease = [](double u) { return u <= 0 ? 0.0 : u >= 1 ? 1.0 : u * u * (3 - 2 * u); };
  if (f < kThroughFirst) return ease(double(f - (kThroughFirst - kRampFrames)) / kRampFrames);
  if (f > kThroughLast) return ease(double(kThroughLast + kRampFrames - f) / kRampFrames);
  return 1.0;
}

Vec3 slerp_direction(const Vec3& a, const Vec3& b, double u) {
  return Quat::Identity().slerp(u, Quat::FromTwoVectors(a, b)) * a;
}

}  // namespace

std::vector<TakeJoint> take_skeleton() {
  std::vector<TakeJoint> j;
  auto add = [&](const std::string& name, const std::string& parent, Vec3 offset, Vec3 end = Vec3::Zero()) {
    j.push_back({name, parent.empty() ? -1 : index_of(j, parent), offset, end});
  };
  add("Hips", "", Vec3::Zero());
  for (const double side : {1.0, -1.0}) {
    const std::string s = side > 0 ? "Left" : "Right", c = side > 0 ? "L" : "R";
    add(c + "HipJoint", "Hips", Vec3::Zero());
    add(s + "UpLeg", c + "HipJoint", Vec3(0.09 * side, -0.06, 0));
    add(s + "Leg", s + "UpLeg", Vec3(0, -0.42, 0));
    add(s + "Foot", s + "Leg", Vec3(0, -0.41, 0));
    add(s + "ToeBase", s + "Foot", Vec3(0, -0.05, 0.12), Vec3(0, 0, 0.06));
  }
  add("LowerBack", "Hips", Vec3::Zero());
  add("Spine", "LowerBack", Vec3(0, 0.12, 0));
  add("Spine1", "Spine", Vec3(0, 0.12, 0));
  add("Neck", "Spine1", Vec3(0, 0.2, 0));
  add("Neck1", "Neck", Vec3(0, 0.06, 0));
  add("Head", "Neck1", Vec3(0, 0.06, 0), Vec3(0, 0.18, 0));
  for (const double side : {1.0, -1.0}) {
    const std::string s = side > 0 ? "Left" : "Right", c = side > 0 ? "L" : "R";
    add(s + "Shoulder", "Spine1", Vec3(0.02 * side, 0.17, 0));
    add(s + "Arm", s + "Shoulder", Vec3(0.16 * side, 0, 0));
    add(s + "ForeArm", s + "Arm", Vec3(0.28 * side, 0, 0));
    add(s + "Hand", s + "ForeArm", Vec3(0.25 * side, 0, 0));
    add(s + "FingerBase", s + "Hand", Vec3(0.05 * side, 0, 0));
    add(s + "HandIndex1", s + "FingerBase", Vec3(0.04 * side, 0, 0), Vec3(0.03 * side, 0, 0));
    add(c + "Thumb", s + "Hand", Vec3(0.03 * side, 0, 0.03), Vec3(0.03 * side, 0, 0.03));
  }
  return j;
}

Vec3 take_root_position(int f, const TakeOptions& options) {
  const double t = f * options.frame_time;
  const double phase = options.walk ? 2 * kPi * kStepsPerSecond * t : 0.0;
  const Vec3 y_up(0.02 * std::sin(phase), kHipHeight + 0.015 * std::cos(2 * phase), options.walk ? kWalkSpeed * t : 0.0);
  return up_turn(options) * y_up;
}

std::vector<Quat> take_rotations(int f, const TakeOptions& options) {
  const std::vector<TakeJoint> joints = take_skeleton();
  std::vector<Quat> r(joints.size(), Quat::Identity());
  const double t = f * options.frame_time;
  const double wave = 2 * kPi * kStepsPerSecond * t;
  const double phase = options.walk ? wave : 0.0;  // the gait's
  auto at = [&](const char* name) -> Quat& { return r[index_of(joints, name)]; };
  at("Hips") = ry(6 * std::sin(phase)) * rx(3);
  for (const double side : {1.0, -1.0}) {
    const std::string s = side > 0 ? "Left" : "Right";
    const double swing = std::sin(phase + (side > 0 ? 0 : kPi));
    at((s + "UpLeg").c_str()) = rx(-25 * swing);
    at((s + "Leg").c_str()) = rx(30 * std::max(0.0, std::sin(phase + (side > 0 ? 0 : kPi) + kPi / 2)) + 5);
    at((s + "Foot").c_str()) = rx(-10 * swing);
  }
  at("Spine") = ry(-3 * std::sin(phase));
  at("Neck") = rx(5);
  at("Head") = ry(10 * std::sin(0.5 * wave));
  // The left arm up, waving at the elbow.
  at("LeftArm") = rz(50) * rx(-10);
  at("LeftForeArm") = rz(30 + 20 * std::sin(3 * wave)) * ry(-20);
  at("LeftHand") = rz(10 * std::sin(3 * wave));
  // The right arm: down at the side, elbow bent forward; or (weight 1) elbow forward and forearm
  // turned in through the belly. Set by world directions of the bones, each relative to its parent.
  const double w = options.hand_through_torso ? through_weight(f) : 0.0;
  const Vec3 upper = slerp_direction(Vec3(-0.3, -0.95, 0.12).normalized(), Vec3(-0.07, -0.85, 0.5).normalized(), w);
  const Vec3 fore = slerp_direction(Vec3(-0.1, -0.45, 0.88).normalized(), Vec3(0.8, 0.0, -0.6).normalized(), w);
  // World rotation of RightShoulder's frame from its ancestors.
  Quat parent = r[0];
  for (const char* name : {"LowerBack", "Spine", "Spine1", "RightShoulder"}) parent = parent * at(name);
  const Vec3 rest_axis = -Vec3::UnitX();
  at("RightArm") = Quat::FromTwoVectors(rest_axis, parent.conjugate() * upper);
  const Quat arm_world = parent * at("RightArm");
  at("RightForeArm") = Quat::FromTwoVectors(rest_axis, arm_world.conjugate() * fore);
  // Turned z up, every joint's rotation is seen in the turned frame (its offsets are turned too).
  const Quat turn = up_turn(options);
  for (Quat& q : r) q = turn * q * turn.conjugate();
  return r;
}

std::vector<Vec3> take_world_positions(int f, const TakeOptions& options) {
  const std::vector<TakeJoint> joints = take_skeleton();
  const std::vector<Quat> local = take_rotations(f, options);
  std::vector<Vec3> p(joints.size());
  std::vector<Quat> w(joints.size());
  for (size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].parent < 0) {
      p[j] = take_root_position(f, options) + up_turn(options) * joints[j].offset;
      w[j] = local[j];
    } else {
      p[j] = p[joints[j].parent] + w[joints[j].parent] * (up_turn(options) * joints[j].offset);
      w[j] = w[joints[j].parent] * local[j];
    }
  }
  return p;
}

namespace {

int axis_of(char c) { return c == 'X' ? 0 : c == 'Y' ? 1 : 2; }

void put(std::ostringstream& out, double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  out << buffer;
}

void put_vector(std::ostringstream& out, const Vec3& v) {
  for (int a = 0; a < 3; ++a) {
    out << ' ';
    put(out, v[a]);
  }
}

}  // namespace

std::string bvh_text(const TakeOptions& options) {
  std::vector<TakeJoint> joints = take_skeleton();
  for (TakeJoint& joint : joints) {
    joint.offset = up_turn(options) * joint.offset;
    joint.end = up_turn(options) * joint.end;
  }
  const double u = 1.0 / options.metres_per_unit;
  const std::string rot = std::string() + options.order[0] + "rotation " + options.order[1] + "rotation " +
                          options.order[2] + "rotation";
  std::ostringstream out;
  out << "HIERARCHY\n";
  // Depth-first: the joint list is already in that order, so each joint's block closes before
  // the next one that is not its descendant.
  std::vector<int> open;
  auto indent = [&](size_t depth) { return std::string(2 * depth, ' '); };
  for (size_t j = 0; j < joints.size(); ++j) {
    while (!open.empty() && open.back() != joints[j].parent) {
      open.pop_back();
      out << indent(open.size()) << "}\n";
    }
    out << indent(open.size()) << (j == 0 ? "ROOT " : "JOINT ") << joints[j].name << "\n" << indent(open.size()) << "{\n";
    const std::string in = indent(open.size() + 1);
    out << in << "OFFSET";
    put_vector(out, joints[j].offset * u);
    out << "\n" << in << "CHANNELS " << (j == 0 || options.six_channels ? "6 Xposition Yposition Zposition " : "3 ") << rot << "\n";
    if (!joints[j].end.isZero()) {
      out << in << "End Site\n" << in << "{\n" << in << "  OFFSET";
      put_vector(out, joints[j].end * u);
      out << "\n" << in << "}\n";
    }
    open.push_back(static_cast<int>(j));
  }
  while (!open.empty()) {
    open.pop_back();
    out << indent(open.size()) << "}\n";
  }
  out << "MOTION\nFrames: " << options.frames << "\nFrame Time: ";
  put(out, options.frame_time);
  out << "\n";
  const Eigen::Index a0 = axis_of(options.order[0]), a1 = axis_of(options.order[1]), a2 = axis_of(options.order[2]);
  for (int f = 0; f < options.frames; ++f) {
    const std::vector<Quat> r = take_rotations(f, options);
    std::ostringstream row;
    for (size_t j = 0; j < joints.size(); ++j) {
      // Position channels add to the OFFSET: the root's hold its position (its OFFSET is zero), other joints' zero.
      if (j == 0) put_vector(row, take_root_position(f, options) * u);
      else if (options.six_channels) put_vector(row, Vec3::Zero());
      const Vec3 e = r[j].toRotationMatrix().eulerAngles(a0, a1, a2) * (180.0 / kPi);
      // eulerAngles gives R = R_a0(e0) R_a1(e1) R_a2(e2): BVH's order of multiplication.
      put_vector(row, Vec3(e[0], e[1], e[2]));
    }
    out << row.str().substr(1) << "\n";
  }
  return out.str();
}

}  // namespace untangle::test

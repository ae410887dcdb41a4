#include "bench/bench_characters.h"

#include <string>

namespace untangle::bench {

namespace {

constexpr double kDeg = kDegToRad;
// Finger proportions (metres): a knuckle row in front of the hand joint, three phalanges each
// longer than the body's 2% segment floor (shorter ones would get no capsule), also when three
// characters one behind the other make the rest extent, which sets that floor, 2.25 m.
constexpr double kKnuckleReach = 0.09;
constexpr double kPhalanx[3] = {0.05, 0.048, 0.046};
constexpr double kPhalanxRadius[3] = {0.011, 0.01, 0.009};
constexpr double kFingerSpread = 0.022;  // between neighbouring fingers across the palm

rig::AngleRange range(double lo_deg, double hi_deg) { return {lo_deg * kDeg, hi_deg * kDeg}; }
const rig::AngleRange kLocked{0.0, 0.0};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

rig::Joint make_joint(const std::string& name, int parent, const Vec3& offset, double radius,
                      std::array<rig::AngleRange, 3> limits) {
  rig::Joint j;
  j.name = name;
  j.parent = parent;
  j.offset = offset;
  j.radius = radius;
  j.limits = limits;
  j.has_limits = true;
  return j;
}

// Five fingers on the hand joint `hand`, pointing along its bone direction `along` (unit, in the
// hand's frame; x for the benchmark rig, with -x on the right hand). They curl about z, towards -y.
void add_fingers(std::vector<rig::Joint>& joints, int hand, const Vec3& along) {
  const std::string base = joints[hand].name;
  const double curl = along.x() >= 0.0 ? -1.0 : 1.0;  // sign of a z turn that bends toward -y
  const rig::AngleRange bend = curl < 0 ? range(-95, 0) : range(0, 95);
  for (int f = 0; f < 5; ++f) {
    const std::string name = base + "Finger" + std::to_string(f + 1);
    // The knuckle carries no capsule of its own (the palm covers it): radius -1.
    const Vec3 knuckle = kKnuckleReach * along + Vec3(0, 0, (f - 2) * kFingerSpread);
    joints.push_back(make_joint(name + "Knuckle", hand, knuckle, -1.0, {kLocked, range(-20, 20), bend}));
    for (int p = 0; p < 3; ++p) {
      const int parent = static_cast<int>(joints.size()) - 1;
      const bool last = p == 2;
      joints.push_back(make_joint(name + std::to_string(p + 1), parent, kPhalanx[p] * along, kPhalanxRadius[p],
                                  last ? std::array<rig::AngleRange, 3>{kLocked, kLocked, kLocked}
                                       : std::array<rig::AngleRange, 3>{kLocked, kLocked, bend}));
    }
  }
}

}  // namespace

rig::Skeleton with_fingers(const rig::Skeleton& skeleton) {
  std::vector<rig::Joint> joints = skeleton.joints();
  const int n = skeleton.joint_count();
  constexpr std::array<rig::AngleRange, 3> kAllLocked{rig::AngleRange{0, 0}, rig::AngleRange{0, 0},
                                                      rig::AngleRange{0, 0}};
  for (int j = 0; j < n; ++j) {
    const std::string& name = skeleton.joint(j).name;
    if (ends_with(name, "Hand") && !skeleton.children(j).empty()) {
      add_fingers(joints, j, skeleton.joint(skeleton.children(j).front()).offset.normalized());
    } else if (ends_with(name, "ToeEnd")) {
      joints.push_back(make_joint(name + "Toe", j, Vec3(0, 0, 0.05), 0.03, {kLocked, kLocked, range(-30, 30)}));
    } else if (name == "HeadEnd") {
      joints.push_back(make_joint("Crown", j, Vec3(0, 0.04, 0), 0.07, kAllLocked));
    }
  }
  return rig::Skeleton(joints, skeleton.root_frame());
}

rig::Skeleton side_by_side(const std::vector<const rig::Skeleton*>& characters, double spacing) {
  std::vector<rig::Joint> joints;
  rig::Joint root;
  root.name = "Pair";
  root.fixed = true;
  root.limits = {kLocked, kLocked, kLocked};
  joints.push_back(root);
  for (size_t c = 0; c < characters.size(); ++c) {
    const int first = static_cast<int>(joints.size());
    for (const rig::Joint& original : characters[c]->joints()) {
      rig::Joint joint = original;
      joint.name = "C" + std::to_string(c + 1) + joint.name;
      joint.parent = joint.parent < 0 ? 0 : joint.parent + first;
      if (original.parent < 0) joint.offset += Vec3(0, 0, static_cast<double>(c) * spacing);
      joints.push_back(joint);
    }
  }
  return rig::Skeleton(joints, characters.front()->root_frame());
}

VecX padded_pose(const VecX& q, const rig::Skeleton& skeleton) {
  VecX out = VecX::Zero(skeleton.coordinate_count());
  out.head(q.size()) = q;
  return out;
}

VecX repeated_pose(const std::vector<VecX>& per_copy) {
  Eigen::Index size = 3;
  for (const VecX& q : per_copy) size += q.size();
  VecX out = VecX::Zero(size);
  Eigen::Index at = 3;
  for (const VecX& q : per_copy) {
    out.segment(at, q.size()) = q;
    at += q.size();
  }
  return out;
}

}  // namespace untangle::bench

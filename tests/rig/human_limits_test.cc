#include "rig/human_limits.h"

#include <gtest/gtest.h>

#include <random>

#include "rig/euler.h"
#include "rig/forward_kinematics.h"
#include "support/humanoid_rig.h"

namespace untangle::rig {
namespace {

using testing::HumanoidOptions;
using testing::HumanoidRig;
using testing::make_named_humanoid;
using testing::Naming;
using testing::RestFrames;

const Naming kNamings[] = {Naming::kMixamo, Naming::kRigify, Naming::kUnreal,     Naming::kVroid,
                           Naming::kVrm,    Naming::kPlain,  Naming::kMeaningless};
const RestFrames kFrames[] = {RestFrames::kIdentity, RestFrames::kBoneAligned, RestFrames::kBoneAlignedRolled};

// The rig variants every property runs over: bare (the benchmark's 22 joints) and full.
std::vector<HumanoidOptions> variants(Naming naming, RestFrames frames, bool a_pose = false) {
  HumanoidOptions bare;
  bare.naming = naming;
  bare.frames = frames;
  bare.a_pose = a_pose;
  bare.clavicles = bare.toes = false;
  HumanoidOptions full = bare;
  full.clavicles = full.toes = full.fingers = full.upper_chest = true;
  full.seed = 7;
  return {bare, full};
}

struct Limited {
  HumanoidLabels labels;
  std::vector<std::string> report;
  Skeleton skeleton;
  JointFrames rest;
};

Limited limit(const HumanoidRig& rig) {
  Limited out;
  out.labels = recognise_humanoid(rig.skeleton);
  std::vector<Joint> joints;
  out.report = apply_human_limits(rig.skeleton, out.labels, joints);
  out.skeleton = Skeleton(joints, rig.skeleton.root_frame());
  forward_kinematics(out.skeleton, rest_pose(out.skeleton), out.rest);
  return out;
}

int find(const HumanoidLabels& labels, BodyPart part, Side side) {
  for (size_t j = 0; j < labels.part.size(); ++j)
    if (labels.part[j] == part && labels.side[j] == side) return static_cast<int>(j);
  return -1;
}

// Joint j's coordinates once it is turned by `turn` in world space, its parent where it was.
Vec3 turned(const Limited& l, int j, const Quat& turn) {
  const Quat w(l.rest.rotation[j]);
  const Quat local = l.skeleton.joint(j).rest * (w.conjugate() * turn * w);
  return coordinates_from_local_rotation(l.skeleton.joint(j), local);
}

bool inside(const Joint& joint, const Vec3& e) {
  for (int a = 0; a < 3; ++a)
    if (e[a] < joint.limits[a].lo - 1e-9 || e[a] > joint.limits[a].hi + 1e-9) return false;
  return true;
}

Quat about(double degrees, const Vec3& axis) { return Quat(Eigen::AngleAxisd(degrees * kDegToRad, axis.normalized())); }

// The four world motions of the brief, for one side (axes in the rigs' world: y up, +z forward).
struct Motions {
  double knee_back, elbow_forward, thigh_forward, head_turn;  // degrees (negative: the wrong way)
};

// Coordinates of each moving joint under the motions, in a fixed order (for comparing rigs), and
// whether every one lies inside its joint's box.
bool motions_inside(const Limited& l, const Motions& m, Side side, std::vector<Vec3>* coordinates = nullptr) {
  bool all = true;
  auto check = [&](int j, const Quat& turn) {
    EXPECT_GE(j, 0);
    if (j < 0) return;
    const Vec3 e = turned(l, j, turn);
    if (coordinates) coordinates->push_back(e);
    all = inside(l.skeleton.joint(j), e) && all;
  };
  const int shin = find(l.labels, BodyPart::kShin, side), forearm = find(l.labels, BodyPart::kForearm, side);
  const int thigh = find(l.labels, BodyPart::kThigh, side);
  if (m.knee_back != 0) check(shin, about(m.knee_back, Vec3::UnitX()));  // the shin swings toward -z
  if (m.elbow_forward != 0) {
    const Vec3 forearm_bone = l.rest.position[find(l.labels, BodyPart::kHand, side)] - l.rest.position[forearm];
    check(forearm, about(m.elbow_forward, forearm_bone.cross(Vec3::UnitZ())));
  }
  if (m.thigh_forward != 0) check(thigh, about(m.thigh_forward, -Vec3::UnitX()));  // the thigh swings toward +z
  if (m.head_turn != 0) {
    // A head turn shares out over the neck chain, as the vertebrae share it.
    std::vector<int> chain;
    for (size_t j = 0; j < l.labels.part.size(); ++j)
      if (l.labels.part[j] == BodyPart::kNeck || l.labels.part[j] == BodyPart::kHead)
        chain.push_back(static_cast<int>(j));
    for (int j : chain) check(j, about(m.head_turn / chain.size(), Vec3::UnitY()));
  }
  return all;
}

TEST(HumanLimits, RecognisesEveryNamingSchemeAndTheTopology) {
  for (Naming naming : kNamings) {
    for (RestFrames frames : kFrames) {
      for (const HumanoidOptions& o : variants(naming, frames, frames == RestFrames::kBoneAligned)) {
        const HumanoidRig rig = make_named_humanoid(o);
        const HumanoidLabels labels = recognise_humanoid(rig.skeleton);
        ASSERT_EQ(labels.scheme, rig.scheme) << rig.skeleton.joint(1).name << ": " << labels.why_not;
        EXPECT_LT((labels.up - Vec3::UnitY()).norm(), 0.05) << rig.scheme;
        EXPECT_LT((labels.forward - Vec3::UnitZ()).norm(), 1e-9) << rig.scheme;
        for (int j = 0; j < rig.skeleton.joint_count(); ++j) {
          const std::string& name = rig.skeleton.joint(j).name;
          if (rig.leaf[j]) {
            EXPECT_TRUE(labels.part[j] == BodyPart::kOther || labels.part[j] == rig.part[j])
                << name << " read as " << body_part_name(labels.part[j]);
            continue;
          }
          EXPECT_EQ(labels.part[j], rig.part[j]) << name << " read as " << body_part_name(labels.part[j]);
          if (rig.part[j] != BodyPart::kOther) EXPECT_EQ(labels.side[j], rig.side[j]) << name;
        }
      }
    }
  }
}

TEST(HumanLimits, SidesComeFromTheBodyNotFromTheOrderOfJoints) {
  HumanoidOptions o = variants(Naming::kMeaningless, RestFrames::kIdentity)[1];
  const HumanoidRig rig = make_named_humanoid(o);
  auto flipped = [](Side s) { return s == Side::kLeft ? Side::kRight : s == Side::kRight ? Side::kLeft : s; };
  // Mirrored left to right: the limbs listed first are now the right ones.
  std::vector<Joint> mirrored = rig.skeleton.joints();
  for (Joint& j : mirrored) j.offset.x() = -j.offset.x();
  const HumanoidLabels m = recognise_humanoid(Skeleton(mirrored, rig.skeleton.root_frame()));
  ASSERT_EQ(m.scheme, "topology") << m.why_not;
  // Turned to face -z: its left is now -x, and only the toes say so.
  Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
  turn.rotate(Eigen::AngleAxisd(kPi, Vec3::UnitY()));
  const HumanoidLabels t = recognise_humanoid(Skeleton(rig.skeleton.joints(), turn));
  ASSERT_EQ(t.scheme, "topology") << t.why_not;
  EXPECT_LT((t.forward + Vec3::UnitZ()).norm(), 1e-9);
  for (int j = 0; j < rig.skeleton.joint_count(); ++j) {
    if (rig.part[j] == BodyPart::kOther) continue;
    EXPECT_EQ(m.side[j], flipped(rig.side[j])) << j;
    EXPECT_EQ(t.side[j], rig.side[j]) << j;
  }
}

TEST(HumanLimits, SaysWhyASkeletonIsNotAHumanoid) {
  // A snake: one chain of 14 joints.
  std::vector<Joint> snake(14);
  for (int j = 0; j < 14; ++j) {
    snake[j].name = "Bone" + std::to_string(j);
    snake[j].parent = j - 1;
    snake[j].offset = Vec3(0, 0, j == 0 ? 0.0 : 0.2);
  }
  const Skeleton s(snake, Eigen::Isometry3d::Identity());
  const HumanoidLabels labels = recognise_humanoid(s);
  EXPECT_TRUE(labels.scheme.empty());
  EXPECT_NE(labels.why_not.find("legs"), std::string::npos) << labels.why_not;
  std::vector<Joint> joints;
  const std::vector<std::string> report = apply_human_limits(s, labels, joints);
  ASSERT_EQ(report.size(), snake.size());
  for (int j = 1; j < 14; ++j) {
    EXPECT_FALSE(joints[j].has_limits);
    EXPECT_NE(report[j].find("not a humanoid"), std::string::npos) << report[j];
  }
  // A humanoid that lost its right arm is not one either, by names or by shape.
  for (Naming naming : {Naming::kMixamo, Naming::kMeaningless}) {
    HumanoidOptions o;
    o.naming = naming;
    const HumanoidRig rig = make_named_humanoid(o);
    const HumanoidLabels whole = recognise_humanoid(rig.skeleton);
    const int arm = find(whole, BodyPart::kClavicle, Side::kRight);
    std::vector<Joint> kept;
    std::vector<int> index(rig.skeleton.joint_count(), -1);
    for (int j = 0; j < rig.skeleton.joint_count(); ++j) {
      if (rig.skeleton.is_ancestor_or_self(arm, j)) continue;
      index[j] = static_cast<int>(kept.size());
      kept.push_back(rig.skeleton.joint(j));
      if (kept.back().parent >= 0) kept.back().parent = index[kept.back().parent];
    }
    const HumanoidLabels one_armed = recognise_humanoid(Skeleton(kept, rig.skeleton.root_frame()));
    EXPECT_TRUE(one_armed.scheme.empty());
    EXPECT_NE(one_armed.why_not.find("arms"), std::string::npos) << one_armed.why_not;
  }
}

TEST(HumanLimits, TheSameWorldMotionGetsTheSameCoordinatesWhateverTheRestFrames) {
  const Motions right_way = {90, 90, 90, 60};
  const Motions wrong_ways[] = {{-30, 0, 0, 0}, {0, -30, 0, 0}, {0, 0, 0, 120}};
  for (Naming naming : {Naming::kMixamo, Naming::kRigify, Naming::kVrm, Naming::kMeaningless}) {
    for (bool full : {false, true}) {
      std::vector<Vec3> reference;
      for (RestFrames frames : kFrames) {
        const HumanoidRig rig = make_named_humanoid(variants(naming, frames)[full ? 1 : 0]);
        const Limited l = limit(rig);
        ASSERT_FALSE(l.labels.scheme.empty()) << l.labels.why_not;
        for (Side side : {Side::kLeft, Side::kRight}) {
          std::vector<Vec3> coordinates;
          EXPECT_TRUE(motions_inside(l, right_way, side, &coordinates)) << rig.scheme << " frames " << int(frames);
          for (const Motions& wrong : wrong_ways)
            EXPECT_FALSE(motions_inside(l, wrong, side)) << rig.scheme << " frames " << int(frames) << " knee "
                                                         << wrong.knee_back << " elbow " << wrong.elbow_forward;
          if (frames == RestFrames::kIdentity) {
            reference.insert(reference.end(), coordinates.begin(), coordinates.end());
            continue;
          }
          const size_t first = side == Side::kLeft ? 0 : reference.size() / 2;
          for (size_t k = 0; k < coordinates.size(); ++k)
            EXPECT_LT((coordinates[k] - reference[first + k]).norm(), 1e-9) << rig.scheme << " motion " << k;
        }
      }
    }
  }
}

TEST(HumanLimits, AnAPoseGetsTheSameAnatomicalBoxAsATPose) {
  for (RestFrames frames : kFrames) {
    HumanoidOptions t_pose = variants(Naming::kMixamo, frames)[1], a_pose = t_pose;
    a_pose.a_pose = true;
    const Limited t = limit(make_named_humanoid(t_pose)), a = limit(make_named_humanoid(a_pose));
    for (Side side : {Side::kLeft, Side::kRight}) {
      const double s = side == Side::kLeft ? 1.0 : -1.0;
      const Vec3 abduction_axis = s * Vec3::UnitZ();  // carries the hanging arm out to its side
      const int arm_t = find(t.labels, BodyPart::kUpperArm, side), arm_a = find(a.labels, BodyPart::kUpperArm, side);
      ASSERT_EQ(arm_t, arm_a);
      int inside_count = 0, outside_count = 0;
      // Poses of the arm from hanging: abduction, then flexion forward, then twist about the bone.
      for (double abduct : {-40.0, -20.0, 0.0, 30.0, 90.0, 150.0, 165.0, 175.0, 190.0})
        for (double flex : {-60.0, -40.0, 0.0, 45.0, 120.0, 165.0, 175.0})
          for (double twist : {0.0, 60.0, -100.0}) {
            const Quat pose =
                about(abduct, abduction_axis) * about(flex, -Vec3::UnitX()) * about(twist, -Vec3::UnitY());
            const bool in_t = inside(t.skeleton.joint(arm_t), turned(t, arm_t, pose * about(-90, abduction_axis)));
            const bool in_a = inside(a.skeleton.joint(arm_a), turned(a, arm_a, pose * about(-45, abduction_axis)));
            EXPECT_EQ(in_t, in_a) << "abduct " << abduct << " flex " << flex << " twist " << twist;
            (in_t ? inside_count : outside_count) += 1;
          }
      EXPECT_GT(inside_count, 20);
      EXPECT_GT(outside_count, 20);
      // The elbow's box is the same too: its rest is straight in both.
      const int elbow = find(t.labels, BodyPart::kForearm, side);
      for (int a_ = 0; a_ < 3; ++a_) {
        EXPECT_NEAR(t.skeleton.joint(elbow).limits[a_].lo, a.skeleton.joint(elbow).limits[a_].lo, 1e-9);
        EXPECT_NEAR(t.skeleton.joint(elbow).limits[a_].hi, a.skeleton.joint(elbow).limits[a_].hi, 1e-9);
      }
    }
  }
}

TEST(HumanLimits, NoTrunkJointTurnsMoreThan35DegreesNorTheTrunkMoreThan75) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Naming naming : kNamings) {
    for (RestFrames frames : kFrames) {
      for (const HumanoidOptions& o : variants(naming, frames)) {
        const Limited l = limit(make_named_humanoid(o));
        std::vector<int> trunk;
        for (int j = 0; j < l.skeleton.joint_count(); ++j)
          if (l.labels.part[j] == BodyPart::kSpine) trunk.push_back(j);
        ASSERT_EQ(trunk.size(), o.upper_chest ? 3u : 2u);
        const double per_joint = std::min(35.0, 75.0 / trunk.size());
        for (int j : trunk) {
          const Joint& joint = l.skeleton.joint(j);
          double largest = 0.0;
          for (int corner = 0; corner < 8 + 200; ++corner) {  // the corners, then inside
            Vec3 e;
            for (int a = 0; a < 3; ++a) {
              const double t = corner < 8 ? ((corner >> a) & 1) : unit(rng);
              e[a] = joint.limits[a].lo + t * (joint.limits[a].hi - joint.limits[a].lo);
            }
            largest = std::max(largest, rotation_angle_between(Quat::Identity(), euler_to_quat(e)) * kRadToDeg);
          }
          EXPECT_LE(largest, per_joint + 1e-9) << joint.name;
          EXPECT_GT(largest, 0.8 * per_joint) << joint.name << ": the trunk should still bend";
        }
        // The chest against the hips, every trunk joint at a corner of its box.
        const int chest = trunk.back();
        JointFrames f;
        for (int sample = 0; sample < 300; ++sample) {
          VecX q = rest_pose(l.skeleton);
          for (int j : trunk)
            for (int a = 0; a < 3; ++a)
              q[3 * j + a] = unit(rng) < 0.5 ? l.skeleton.lower(3 * j + a) : l.skeleton.upper(3 * j + a);
          forward_kinematics(l.skeleton, q, f);
          const double turn = rotation_angle_between(Quat(f.rotation[chest]), Quat(l.rest.rotation[chest])) * kRadToDeg;
          EXPECT_LE(turn, 75.0 + 1e-9);
        }
      }
    }
  }
}

TEST(HumanLimits, BoxesHoldTheRestPoseAndKeepYAwayFromGimbalLock) {
  for (Naming naming : {Naming::kMixamo, Naming::kUnreal, Naming::kMeaningless}) {
    for (RestFrames frames : kFrames) {
      for (bool a_pose : {false, true}) {
        const Limited l = limit(make_named_humanoid(variants(naming, frames, a_pose)[1]));
        for (int j = 1; j < l.skeleton.joint_count(); ++j) {
          const Joint& joint = l.skeleton.joint(j);
          if (!joint.has_limits) continue;
          for (int a = 0; a < 3; ++a) {
            EXPECT_LE(joint.limits[a].lo, 0.0) << joint.name;
            EXPECT_GE(joint.limits[a].hi, 0.0) << joint.name;
          }
          const double y = joint.limits[1].hi - joint.limits[1].lo;
          EXPECT_LE(y, joint.limits[0].hi - joint.limits[0].lo + 1e-12) << joint.name;
          EXPECT_LE(y, joint.limits[2].hi - joint.limits[2].lo + 1e-12) << joint.name;
          EXPECT_LT(std::max(-joint.limits[1].lo, joint.limits[1].hi), 86.0 * kDegToRad) << joint.name;
        }
      }
    }
  }
}

TEST(HumanLimits, KeepsTheFilesLimitsAndReportsEveryJoint) {
  HumanoidOptions o;
  o.naming = Naming::kUnreal;  // with a root bone on the floor above the pelvis
  const HumanoidRig rig = make_named_humanoid(o);
  std::vector<Joint> given = rig.skeleton.joints();
  for (const char* name : {"lowerarm_l", "spine_02"}) {
    Joint& joint = given[rig.skeleton.find(name)];
    joint.has_limits = true;
    joint.limits = {AngleRange{-0.1, 0.2}, AngleRange{0.0, 0.0}, AngleRange{-1.0, 1.5}};
  }
  const Skeleton s(given, rig.skeleton.root_frame());
  const HumanoidLabels labels = recognise_humanoid(s);
  std::vector<Joint> joints;
  const std::vector<std::string> report = apply_human_limits(s, labels, joints);
  ASSERT_EQ(report.size(), given.size());
  for (const char* name : {"lowerarm_l", "spine_02"}) {
    const int j = s.find(name);
    EXPECT_EQ(report[j], std::string(name) + ": kept the file's extras.limits_deg");
    EXPECT_TRUE(joints[j].axes.coeffs() == given[j].axes.coeffs());
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(joints[j].limits[a].lo, given[j].limits[a].lo);
      EXPECT_EQ(joints[j].limits[a].hi, given[j].limits[a].hi);
    }
  }
  EXPECT_EQ(report[s.find("lowerarm_r")], "lowerarm_r: elbow limits (unreal names)");
  EXPECT_EQ(report[s.find("calf_l")], "calf_l: knee limits (unreal names)");
  EXPECT_NE(report[0].find("root, left as it is"), std::string::npos);
  EXPECT_FALSE(joints[0].has_limits);
  // The pelvis under the root would only turn the whole body: locked.
  const int pelvis = s.find("pelvis");
  EXPECT_NE(report[pelvis].find("locked"), std::string::npos);
  for (int a = 0; a < 3; ++a) EXPECT_TRUE(joints[pelvis].limits[a].locked());
  // The head's top is not a joint that moves anything.
  EXPECT_EQ(report[s.find("head_end")], "head_end: not recognised, left free");
  EXPECT_FALSE(joints[s.find("head_end")].has_limits);
}

}  // namespace
}  // namespace untangle::rig

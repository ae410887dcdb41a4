#include "rig/humanoid_names.h"

#include <gtest/gtest.h>

namespace untangle::rig {
namespace {

struct Case {
  const char* name;
  BodyPart part;
  Side side;
};

TEST(HumanoidNames, ReadsEverySchemeBehindItsPrefix) {
  const Case cases[] = {
      // Mixamo / Ready Player Me, with the prefixes exporters leave.
      {"mixamorig:Hips", BodyPart::kPelvis, Side::kCenter},
      {"mixamorig1:Spine2", BodyPart::kSpine, Side::kCenter},
      {"mixamorig_LeftForeArm", BodyPart::kForearm, Side::kLeft},
      {"LeftShoulder", BodyPart::kClavicle, Side::kLeft},
      {"RightArm", BodyPart::kUpperArm, Side::kRight},
      {"LeftHandIndex1", BodyPart::kFinger, Side::kLeft},
      {"RightUpLeg", BodyPart::kThigh, Side::kRight},
      {"LeftLeg", BodyPart::kShin, Side::kLeft},
      {"LeftToeBase", BodyPart::kToe, Side::kLeft},
      {"Armature_mixamorig:Neck", BodyPart::kNeck, Side::kCenter},
      // Blender / Rigify, every way of writing the side.
      {"DEF-upper_arm.L", BodyPart::kUpperArm, Side::kLeft},
      {"ORG-forearm.R", BodyPart::kForearm, Side::kRight},
      {"thigh_L", BodyPart::kThigh, Side::kLeft},
      {"shin.r", BodyPart::kShin, Side::kRight},
      {"foot-L", BodyPart::kFoot, Side::kLeft},
      {"spine.003", BodyPart::kSpine, Side::kCenter},
      {"DEF-f_index.02.L", BodyPart::kFinger, Side::kLeft},
      // Unreal.
      {"pelvis", BodyPart::kPelvis, Side::kCenter},
      {"spine_01", BodyPart::kSpine, Side::kCenter},
      {"clavicle_l", BodyPart::kClavicle, Side::kLeft},
      {"lowerarm_r", BodyPart::kForearm, Side::kRight},
      {"calf_l", BodyPart::kShin, Side::kLeft},
      {"ball_r", BodyPart::kToe, Side::kRight},
      {"index_01_l", BodyPart::kFinger, Side::kLeft},
      // VRM humanoid and VRoid.
      {"upperChest", BodyPart::kSpine, Side::kCenter},
      {"leftUpperArm", BodyPart::kUpperArm, Side::kLeft},
      {"rightLowerLeg", BodyPart::kShin, Side::kRight},
      {"leftThumbMetacarpal", BodyPart::kFinger, Side::kLeft},
      {"leftToes", BodyPart::kToe, Side::kLeft},
      {"J_Bip_C_Hips", BodyPart::kPelvis, Side::kCenter},
      {"J_Bip_L_LowerArm", BodyPart::kForearm, Side::kLeft},
      {"J_Bip_R_UpperLeg", BodyPart::kThigh, Side::kRight},
      // Plain and Biped names.
      {"L_Thigh", BodyPart::kThigh, Side::kLeft},
      {"Left_Knee", BodyPart::kShin, Side::kLeft},
      {"R_Elbow", BodyPart::kForearm, Side::kRight},
      {"Bip01 L UpperArm", BodyPart::kUpperArm, Side::kLeft},
      {"CC_Base_R_Calf", BodyPart::kShin, Side::kRight},
  };
  for (const Case& c : cases) {
    const NameClue clue = read_joint_name(c.name);
    EXPECT_EQ(clue.part, c.part) << c.name << " read as " << body_part_name(clue.part) << " (" << clue.core << ")";
    EXPECT_EQ(clue.side, c.side) << c.name;
    EXPECT_FALSE(clue.helper) << c.name;
  }
}

TEST(HumanoidNames, EndTwistIkAndContinuationBonesAreHelpers) {
  for (const char* name :
       {"HeadTop_End", "mixamorig:LeftToe_End", "upperarm_twist_01_l", "ik_foot_l", "MCH-shin.L", "DEF-upper_arm.L.001",
        "J_Adj_L_FaceEye", "J_Sec_Hair1_01", "LeftForeArmRoll", "calf_twist_02_r"}) {
    const NameClue clue = read_joint_name(name);
    EXPECT_TRUE(clue.helper) << name;
    EXPECT_EQ(clue.part, BodyPart::kOther) << name;
  }
  EXPECT_EQ(read_joint_name("Bone.001").part, BodyPart::kOther);
  EXPECT_EQ(read_joint_name("root").part, BodyPart::kOther);
}

TEST(HumanoidNames, WordsThatDependOnTheRestOfTheSkeleton) {
  // SMPL: the collar is the clavicle, so the shoulder is the upper arm; the foot is past the ankle.
  const std::vector<NameClue> smpl = read_joint_names(
      {"Pelvis", "L_Hip", "L_Knee", "L_Ankle", "L_Foot", "L_Collar", "L_Shoulder", "L_Elbow", "L_Wrist", "L_Hand"});
  const BodyPart expected[] = {BodyPart::kPelvis, BodyPart::kThigh,    BodyPart::kShin,     BodyPart::kFoot,
                               BodyPart::kToe,    BodyPart::kClavicle, BodyPart::kUpperArm, BodyPart::kForearm,
                               BodyPart::kHand,   BodyPart::kFinger};
  for (size_t j = 0; j < smpl.size(); ++j) EXPECT_EQ(smpl[j].part, expected[j]) << j;
  // Mixamo: no collar, so the shoulder is the clavicle; an unsided hip is the pelvis.
  const std::vector<NameClue> mixamo = read_joint_names({"Hip", "LeftShoulder", "LeftArm", "LeftFoot"});
  EXPECT_EQ(mixamo[0].part, BodyPart::kPelvis);
  EXPECT_EQ(mixamo[1].part, BodyPart::kClavicle);
  EXPECT_EQ(mixamo[3].part, BodyPart::kFoot);
}

TEST(HumanoidNames, NamesTheScheme) {
  auto scheme = [](std::vector<std::string> names) { return naming_scheme(names, read_joint_names(names)); };
  EXPECT_EQ(scheme({"Hips", "LeftUpLeg", "LeftLeg", "RightUpLeg", "RightLeg"}), "mixamo");
  EXPECT_EQ(scheme({"spine", "thigh.L", "shin.L"}), "rigify");
  EXPECT_EQ(scheme({"pelvis", "thigh_l", "calf_l"}), "unreal");
  EXPECT_EQ(scheme({"hips", "leftUpperLeg", "leftLowerLeg"}), "vrm");
  EXPECT_EQ(scheme({"J_Bip_C_Hips", "J_Bip_L_UpperLeg", "J_Bip_L_LowerLeg"}), "vrm");
  EXPECT_EQ(scheme({"Pelvis", "L_Thigh", "Left_Knee"}), "plain");
}

}  // namespace
}  // namespace untangle::rig

#pragma once
// What a joint's name says about the body part it moves. Covers the naming of Mixamo / Ready
// Player Me, Blender (Rigify), Unreal, VRM / VRoid, 3ds Max Biped, Character Creator and plain
// names, behind whatever prefix the exporter added (mixamorig:, DEF-, J_Bip_L_, Armature_, ...).
#include <string>
#include <vector>

#include "rig/human_limits.h"

namespace untangle::rig {

struct NameClue {
  BodyPart part = BodyPart::kOther;  // kOther: the name says nothing, or names a helper
  Side side = Side::kCenter;
  bool helper = false;  // an end, twist, IK or control bone, or a B-bone continuation (".L.001")
  std::string core;     // lower case, without prefix, side, separators and digits ("upperarm")
};

// One name on its own.
NameClue read_joint_name(const std::string& name);

// names  #joints. Reads every name, then settles the words whose meaning depends on the others:
// "shoulder" is the upper arm when that side also has a "collar"/"clavicle" (SMPL), else the
// clavicle (Mixamo); a sided "hip" is the thigh, an unsided one the pelvis; "foot" is the toes when
// that side has an "ankle"; "hand" is past the wrist when that side has a "wrist".
std::vector<NameClue> read_joint_names(const std::vector<std::string>& names);

// Which naming scheme the names follow, judged by prefixes and by how the thighs and shins are
// called: "mixamo", "rigify", "unreal", "vrm" or "plain".
std::string naming_scheme(const std::vector<std::string>& names, const std::vector<NameClue>& clues);

}  // namespace untangle::rig

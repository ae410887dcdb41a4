#pragma once
// Human joint limits for rigs that carry none. Character files from Mixamo, Blender, Unreal, VRM and
// the like give no joint limits, so every joint would be a free ball joint and unfolding would
// break necks. recognise_humanoid labels each joint with the body part it moves (from its name,
// else from the shape of the rest skeleton); apply_human_limits gives each recognised joint without
// limits a coordinate frame (Joint::axes) in which x, y, z are flexion, abduction and twist, and
// anatomical ranges in that frame, measured from the anatomical neutral pose whatever the file's
// rest pose (T or A) and rest frames (identity, bone-aligned, any roll) are.
#include <string>
#include <vector>

#include "core/types.h"
#include "rig/skeleton.h"

namespace untangle::rig {

enum class BodyPart {
  kOther,     // not recognised, or an end / helper bone outside the body's chains
  kLink,      // a helper inside a chain (twist bone, B-bone segment, hip link): locked
  kPelvis,    // the hips, where the legs and the trunk meet
  kSpine,     // every trunk joint above the hips up to the chest (where the arms branch)
  kNeck,      // the joints between the chest and the head
  kHead,      // the skull's joint atop the neck
  kClavicle,  // the joint between the chest and an upper arm
  kUpperArm,  // the shoulder joint
  kForearm,   // the elbow
  kHand,      // the wrist
  kFinger,    // any joint of a finger or thumb
  kThigh,     // the hip joint
  kShin,      // the knee
  kFoot,      // the ankle
  kToe,       // the toes' joint (ball of the foot)
};

enum class Side { kCenter, kLeft, kRight };

// Lower-case name of a part ("upper arm", "shin", ...), for reports and tests.
const char* body_part_name(BodyPart part);

struct HumanoidLabels {
  std::string scheme;   // "mixamo", "rigify", "unreal", "vrm", "plain" (names) or "topology"; empty: not a humanoid
  std::string why_not;  // when scheme is empty: why the skeleton is not a humanoid
  std::vector<BodyPart> part;    // #joints
  std::vector<Side> side;        // #joints
  Vec3 up = Vec3::UnitY();       // body axes in world space at rest: hips -> head,
  Vec3 forward = Vec3::UnitZ();  // where the toes point (glTF's +Z without toes); left = up x forward
};

// Labels every joint of the rest skeleton (q = 0, world space, root frame included).
HumanoidLabels recognise_humanoid(const Skeleton& skeleton);

// joints  #joints: the skeleton's joints, where each recognised joint without limits
//         (Joint::has_limits false) gets anatomical axes and limits, links and a non-root pelvis
//         are locked, and the root, joints with the file's limits and unrecognised joints are
//         kept as they are. Nothing changes when labels.scheme is empty.
// Returns #joints report lines ("LeftForeArm: elbow limits (mixamo names)").
// Build a new Skeleton from `joints` to use them.
std::vector<std::string> apply_human_limits(const Skeleton& skeleton, const HumanoidLabels& labels,
                                            std::vector<Joint>& joints);

}  // namespace untangle::rig

#pragma once
// Humanoid skeletons as character files bring them: the benchmark rig's layout (metres, y up,
// facing +z, left = +x) named after one of the common schemes, with one of the common kinds of
// rest frames, in a T- or an A-pose, without joint limits. For the human-limits tests.
#include <string>
#include <vector>

#include "rig/human_limits.h"
#include "rig/skeleton.h"

namespace untangle::testing {

enum class Naming { kMixamo, kRigify, kUnreal, kVroid, kVrm, kPlain, kMeaningless };
enum class RestFrames {
  kIdentity,           // every rest rotation identity (our own exports, many converters)
  kBoneAligned,        // local +Y along the bone, like Blender, roll 0; the root frame turned
  kBoneAlignedRolled,  // the same with a random roll about every bone
};

struct HumanoidOptions {
  Naming naming = Naming::kMixamo;
  RestFrames frames = RestFrames::kIdentity;
  bool a_pose = false;       // arms 45 degrees down instead of straight out
  bool clavicles = true;     // a clavicle between the chest and each upper arm
  bool toes = true;          // a toe joint between the foot and the toe tip
  bool fingers = false;      // index and middle finger chains instead of one hand tip
  bool upper_chest = false;  // three trunk joints instead of two
  unsigned seed = 1;         // of the random roll
};

struct HumanoidRig {
  rig::Skeleton skeleton;
  std::vector<rig::BodyPart> part;  // #joints expected labels
  std::vector<rig::Side> side;      // #joints
  std::vector<bool> leaf;           // #joints; a leaf's label may be kOther or its chain's part
  std::string scheme;               // what recognise_humanoid should say
};

HumanoidRig make_named_humanoid(const HumanoidOptions& options);

}  // namespace untangle::testing

#pragma once
// The library of tangled poses (assets/poses/): each is a script of stages, a few joint targets
// each, walked one after the other from the rest pose by certified straight steps in joint
// coordinates. A stage whose target would make limbs intersect stops where the walk first comes
// within the margin, so the pose ends hugging the tangle instead of passing through it; going
// back by a straight slerp then has to pass through, which is what makes the pose tangled.
#include <string>
#include <vector>

#include "core/status.h"
#include "core/types.h"
#include "rig/body.h"
#include "rig/skeleton.h"

namespace untangle::cli {

struct PoseKey {
  std::string joint;
  double x, y, z;  // degrees, joint coordinates (rest · Rz · Ry · Rx)
};

struct PoseRecipe {
  std::string name;
  std::string description;
  std::vector<std::vector<PoseKey>> stages;  // each stage changes the targets of a few joints
  std::vector<bool> slide;                   // per stage: slide along contacts instead of stopping
};

// The script (assets/poses/poses.txt): '#' comments; "pose NAME description words" starts a
// pose; each "stage JOINT X Y Z [JOINT X Y Z ...]" line adds a stage (degrees) that stops at the
// first contact, each "slide ..." line one that slides along contacts. Errors give the line.
StatusOr<std::vector<PoseRecipe>> parse_pose_script(const std::string& text, const std::string& path);

struct MadePose {
  std::string name;
  VecX q;
  double min_clearance = 0.0;   // of the pose (metres)
  bool tangled = false;         // the straight slerp back to rest penetrates
  double slerp_contact_time = -1.0;
  std::vector<double> stage_progress;  // per stage, fraction of the way to its target walked
  std::vector<int> stage_closest_pair;  // per stage, the closest pair where it stopped (Body::pairs)
};

// Walks a recipe on `skeleton`; joints the recipe names that the skeleton lacks are an error.
StatusOr<MadePose> make_pose(const rig::Skeleton& skeleton, const rig::Body& body, const PoseRecipe& recipe,
                             double margin = 0.006);

// Whether per-joint slerp from q to the rest pose penetrates (and when, in [0, 1]).
bool slerp_to_rest_penetrates(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& q,
                              double* contact_time = nullptr);

}  // namespace untangle::cli

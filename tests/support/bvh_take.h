#pragma once
// A motion-capture take written by the project, for the BVH tests: a 31-joint humanoid with the
// CMU takes' joint names (Hips, LHipJoint, LeftUpLeg, ..., LowerBack, Spine1, Neck1, LeftShoulder,
// LeftFingerBase, LThumb) in T-pose, y up, facing +z, walking forward and waving its left hand
// while the right arm swings down and — for about 20 frames — drives the right hand into the belly.
// Its own forward kinematics give the world positions every importer must reproduce.
#include <string>
#include <vector>

#include "core/types.h"

namespace untangle::test {

struct TakeJoint {
  std::string name;
  int parent = -1;
  Vec3 offset = Vec3::Zero();  // metres
  Vec3 end = Vec3::Zero();     // End Site offset, metres; zero: no End Site
};

struct TakeOptions {
  std::string order = "ZXY";            // rotation channel order of every joint (CMU's is ZXY)
  int frames = 120;
  double frame_time = 1.0 / 30.0;
  bool hand_through_torso = true;       // false: the right hand stays at the side
  double metres_per_unit = 0.0254 / 0.45;  // the CMU takes' unit
  bool six_channels = false;            // position channels on every joint (some exporters write them)
  bool walk = true;                     // false: standing still (feet planted), the left hand still waving
  bool z_up = false;                    // written z up, as some tools do: the whole take turned +90 degrees about x
};

// Frames in which the right hand is held fully inside the torso (the swing in and out adds more).
constexpr int kThroughFirst = 55;
constexpr int kThroughLast = 74;

std::vector<TakeJoint> take_skeleton();
// Local rotations (#joints) and the root's position (metres) at frame f.
std::vector<Quat> take_rotations(int f, const TakeOptions& options);
Vec3 take_root_position(int f, const TakeOptions& options);
// World positions (metres) of every joint at frame f: the take's own forward kinematics.
std::vector<Vec3> take_world_positions(int f, const TakeOptions& options);
// The take as BVH text.
std::string bvh_text(const TakeOptions& options);

}  // namespace untangle::test

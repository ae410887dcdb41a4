#pragma once
// BVH (Biovision hierarchy) motion-capture takes: the HIERARCHY (ROOT / JOINT / End Site, OFFSET,
// CHANNELS in any order of X/Y/Z position and rotation) and the MOTION (Frames, Frame Time, one row
// of channel values per frame), read as the file states them: file units, degrees. A joint's local
// transform is T(OFFSET + its position channels) · R1 · R2 · R3, the rotations multiplied in the
// order the CHANNELS line lists them (the convention of the CMU takes and of the exporters that
// write them). bvh_import.h turns a take into a character.
#include <string>
#include <vector>

#include "core/status.h"
#include "core/types.h"

namespace untangle::io {

enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

struct BvhJoint {
  std::string name;
  int parent = -1;                   // index into BvhTake::joints, -1 for the root
  Vec3 offset = Vec3::Zero();        // in the parent's frame, file units
  std::vector<BvhChannel> channels;  // in the order the file lists them (3 or 6)
  int first_value = 0;               // column of the first channel in a frame row
  bool has_end = false;              // an End Site below this joint
  Vec3 end_offset = Vec3::Zero();    // the End Site's OFFSET, file units
};

struct BvhTake {
  std::string path;                  // for messages
  std::vector<BvhJoint> joints;      // parent before child (the file's order)
  double frame_time = 0.0;           // seconds
  int frame_count = 0;
  int values_per_frame = 0;          // sum of every joint's channel count
  std::vector<double> values;        // frame_count x values_per_frame, row by row
  double value(int frame, int column) const { return values[static_cast<size_t>(frame) * values_per_frame + column]; }
};

// Bounds past which a file is refused rather than read: far beyond any capture rig (a full body
// with fingers and face markers has a few hundred joints) and any take one character plays (ten
// million values are 14 minutes of a CMU take, 96 values a frame at 120 fps).
constexpr int kMaxBvhJoints = 1000;
constexpr long long kMaxBvhValues = 10000000;
constexpr long long kMaxBvhFileBytes = 256ll << 20;
constexpr double kMinBvhFrameTime = 1e-4;
constexpr double kMaxBvhFrameTime = 10.0;

// Parses BVH text. Errors name `path`, the line and the problem ("take.bvh:42: frame 7 has 58
// values, the hierarchy has 62 channels").
StatusOr<BvhTake> parse_bvh(const std::string& text, const std::string& path);

// Reads and parses a .bvh file.
StatusOr<BvhTake> read_bvh(const std::string& path);

// Joint j's local rotation at frame f: its rotation channels (degrees) multiplied in file order.
Quat bvh_local_rotation(const BvhTake& take, int frame, int j);
// Joint j's local translation at frame f (file units): OFFSET plus its position channels.
Vec3 bvh_local_translation(const BvhTake& take, int frame, int j);

}  // namespace untangle::io

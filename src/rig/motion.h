#pragma once
// Motions: what the solver produces (poses at a fixed frame rate) and what a file holds (keyed
// local rotations, sampled on one common time grid so that every interval is one slerp per joint).
#include <vector>

#include "core/types.h"

namespace untangle::rig {

struct Motion {
  double fps = 30.0;
  std::vector<VecX> frames;  // #frames poses q (skeleton.h)
  double duration() const { return frames.empty() ? 0.0 : (frames.size() - 1) / fps; }
};

enum class KeyInterpolation { kLinear, kStep };

// Local joint rotations at key times; between two keys every joint slerps (kLinear) or holds (kStep).
struct KeyedMotion {
  std::vector<double> times;               // #keys, increasing
  std::vector<std::vector<Quat>> rotation;  // #keys x #joints local rotations
  KeyInterpolation interpolation = KeyInterpolation::kLinear;
};

}  // namespace untangle::rig

namespace untangle::rig {
class Skeleton;
// The keys a motion becomes when written: each frame's local joint rotations at k / fps.
KeyedMotion keyed_from_motion(const Skeleton& skeleton, const Motion& motion);
}  // namespace untangle::rig

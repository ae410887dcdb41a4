#pragma once
// The solved motion as a clip: scrub, play at its frame rate, loop.
#include "rig/motion.h"

namespace untangle::ui {

class Timeline {
 public:
  void set_motion(rig::Motion motion);
  void clear() { motion_ = {}; time_ = 0.0; playing = false; }
  bool empty() const { return motion_.frames.empty(); }
  const rig::Motion& motion() const { return motion_; }

  void advance(double dt);  // while playing; wraps when looping, else stops at the end
  void set_time(double t);  // scrub
  double time() const { return time_; }
  int frame() const;        // index of the frame shown at time()
  const VecX& pose() const { return motion_.frames[frame()]; }

  bool playing = false;
  bool loop = true;

 private:
  rig::Motion motion_;
  double time_ = 0.0;
};

}  // namespace untangle::ui

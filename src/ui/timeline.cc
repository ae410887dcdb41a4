#include "ui/timeline.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace untangle::ui {

void Timeline::set_motion(rig::Motion motion) {
  motion_ = std::move(motion);
  time_ = 0.0;
}

void Timeline::advance(double dt) {
  if (!playing || empty()) return;
  const double duration = motion_.duration();
  time_ += dt;
  if (time_ > duration) {
    if (loop && duration > 0.0) {
      time_ = std::fmod(time_, duration);
    } else {
      time_ = duration;
      playing = false;
    }
  }
}

void Timeline::set_time(double t) { time_ = std::clamp(t, 0.0, motion_.duration()); }

int Timeline::frame() const {
  if (empty()) return 0;
  const int last = int(motion_.frames.size()) - 1;
  return std::clamp(int(std::lround(time_ * motion_.fps)), 0, last);
}

}  // namespace untangle::ui

#include "ui/timeline.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "rig/forward_kinematics.h"

namespace untangle::ui {

void Timeline::set_motion(rig::Motion motion, const std::string& name, bool computed) {
  set_clips({Clip{name, std::move(motion), computed}});
}

void Timeline::set_clips(std::vector<Clip> clips) {
  clips_ = std::move(clips);
  current_ = 0;
  time_ = 0.0;
  playing = false;
}

void Timeline::add_clip(Clip clip) {
  clips_.push_back(std::move(clip));
  select(int(clips_.size()) - 1);
}

void Timeline::drop_computed() {
  const bool was_computed = computed();
  clips_.erase(std::remove_if(clips_.begin(), clips_.end(), [](const Clip& c) { return c.computed; }), clips_.end());
  if (was_computed || current_ >= int(clips_.size())) {
    current_ = 0;
    time_ = 0.0;
    playing = false;
  }
}

void Timeline::remove_named(const std::string& name) {
  const auto at = std::find_if(clips_.begin(), clips_.end(), [&](const Clip& c) { return c.computed && c.name == name; });
  if (at == clips_.end()) return;
  const int index = int(at - clips_.begin());
  clips_.erase(at);
  if (current_ >= index) select(std::max(0, current_ - (current_ > index ? 1 : 0)));
}

void Timeline::select(int index) {
  if (index < 0 || index >= int(clips_.size())) return;
  current_ = index;
  time_ = 0.0;
  playing = false;
}

void Timeline::advance(double dt) {
  if (!playing || empty()) return;
  const double duration = motion().duration();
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

void Timeline::set_time(double t) {
  if (!empty()) time_ = std::clamp(t, 0.0, motion().duration());
}

void Timeline::step(int frames) {
  if (empty()) return;
  playing = false;
  const int last = int(motion().frames.size()) - 1;
  time_ = std::clamp(frame() + frames, 0, last) / motion().fps;
}

int Timeline::frame() const {
  if (empty()) return 0;
  const int last = int(motion().frames.size()) - 1;
  return std::clamp(int(std::lround(time_ * motion().fps)), 0, last);
}

rig::Motion sample_keys(const rig::Skeleton& skeleton, const rig::KeyedMotion& keys, double fps) {
  rig::Motion motion;
  motion.fps = fps;
  if (keys.times.empty()) return motion;
  const double start = keys.times.front(), duration = keys.times.back() - start;
  const int frames = 1 + int(std::lround(duration * fps));
  const int n = skeleton.joint_count();
  for (int f = 0; f < frames; ++f) {
    const double t = std::min(start + f / fps, keys.times.back());
    const std::size_t i = std::min<std::size_t>(
        std::upper_bound(keys.times.begin(), keys.times.end(), t) - keys.times.begin(), keys.times.size() - 1);
    const std::size_t lo = i == 0 ? 0 : i - 1;
    const double span = keys.times[i] - keys.times[lo];
    double u = span > 0.0 ? (t - keys.times[lo]) / span : 0.0;
    if (keys.interpolation == rig::KeyInterpolation::kStep) u = t >= keys.times[i] ? 1.0 : 0.0;
    VecX q(skeleton.coordinate_count());
    for (int j = 0; j < n; ++j) {
      const Quat local = keys.rotation[lo][j].slerp(u, keys.rotation[i][j]).normalized();
      q.segment<3>(3 * j) = rig::coordinates_from_local_rotation(skeleton.joint(j), local);
    }
    motion.frames.push_back(q);
  }
  return motion;
}

int tick_step(int frames, double pixels, double min_pixels) {
  if (frames <= 0 || pixels <= 0.0) return 1;
  const double per_frame = pixels / frames;
  for (int scale = 1;; scale *= 10) {
    for (int m : {1, 2, 5}) {
      if (m * scale * per_frame >= min_pixels || m * scale >= frames) return m * scale;
    }
  }
}

}  // namespace untangle::ui

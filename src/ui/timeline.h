#pragma once
// The timeline's clips: a file's own animations and the motion a run computed. One is shown at a
// time, to scrub, play at its frame rate, loop and step frame by frame.
#include <string>
#include <vector>

#include "rig/motion.h"
#include "rig/skeleton.h"

namespace untangle::ui {

struct Clip {
  std::string name;
  rig::Motion motion;
  bool computed = false;  // made by a run here (not read from the file)
  int animation = -1;     // the file's animation it shows or repairs (index; -1: none)
  int ghost_of = -1;      // a repaired clip: the clip of its original, drawn as a ghost beside it
  rig::KeyedMotion keys = {};  // a repaired clip: its keys, which Export writes
};

class Timeline {
 public:
  // One clip, shown from its start (a computed motion).
  void set_motion(rig::Motion motion, const std::string& name = "motion", bool computed = true);
  void set_clips(std::vector<Clip> clips);  // shows the first
  void add_clip(Clip clip);                 // and shows it
  void drop_computed();                     // the computed clips go; the file's stay
  void remove_named(const std::string& name);  // a computed clip of that name goes (a redone repair)
  void clear() { clips_.clear(); current_ = 0; time_ = 0.0; playing = false; }
  bool empty() const { return clips_.empty() || clips_[current_].motion.frames.empty(); }
  const std::vector<Clip>& clips() const { return clips_; }
  int current() const { return current_; }
  void select(int index);  // shows clip `index` from its start, paused
  const rig::Motion& motion() const { return clips_.at(current_).motion; }
  bool computed() const { return !clips_.empty() && clips_[current_].computed; }

  void advance(double dt);  // while playing; wraps when looping, else stops at the end
  void set_time(double t);  // scrub
  void step(int frames);    // frames forward (negative: back), clamped to the clip, paused
  double time() const { return time_; }
  int frame() const;        // index of the frame shown at time()
  const VecX& pose() const { return motion().frames[frame()]; }

  bool playing = false;
  bool loop = true;

 private:
  std::vector<Clip> clips_;
  int current_ = 0;
  double time_ = 0.0;
};

// A file's keyed animation as frames at `fps` from its first key to its last (each joint slerps
// between keys, or holds for step keys), in the skeleton's coordinates.
rig::Motion sample_keys(const rig::Skeleton& skeleton, const rig::KeyedMotion& keys, double fps);

// Where the timeline puts frame ticks: every `step` frames (1, 2, 5, 10, 20, 50, ...) so that
// ticks sit at least min_pixels apart on a bar `pixels` wide showing `frames` frames.
int tick_step(int frames, double pixels, double min_pixels);

}  // namespace untangle::ui

#pragma once
// Scripted input for the editor (--events FILE): one event a line, played one frame after another
// by the frame loop in the window and headless alike. Platform-free: positions are pixels from the
// window's top left, keys are ui/keys.h codes, so tests can parse and play a script with no GL.
//
//   move X Y                     the pointer to (X, Y)                              1 frame
//   down BUTTON [MODS]           press left/middle/right (MODS held until `up`)     1 frame
//   up BUTTON                    release it                                         1 frame
//   drag X1 Y1 X2 Y2 FRAMES [MODS]  the pointer along the line, buttons as they are  FRAMES frames
//   key NAME [MODS]              press and release a key (a..z, 0..9, escape, enter,
//                                pageup, kp1, ...; see key_code)                    2 frames
//   wheel CLICKS                 turn the mouse wheel (+ away from the user)        1 frame
//   wait FRAMES                  nothing                                            FRAMES frames
//   MODS: ctrl, shift, alt, super joined by '+' (ctrl+shift). '#' starts a comment.
#include <string>
#include <vector>

#include "core/status.h"

namespace untangle::app {

struct Mods {
  bool ctrl = false, shift = false, alt = false, super = false;
};

enum class EventKind { kMove, kDown, kUp, kDrag, kKey, kWheel, kWait };

struct ScriptEvent {
  EventKind kind = EventKind::kWait;
  double x1 = 0.0, y1 = 0.0, x2 = 0.0, y2 = 0.0;  // move: (x1, y1); drag: from (x1, y1) to (x2, y2)
  int button = 0;   // ImGui's numbering: 0 left, 1 right, 2 middle
  int key = -1;     // ui/keys.h code
  int frames = 1;   // how many frames the event takes
  double wheel = 0.0;
  Mods mods;
  int line = 0;     // in the script file, for messages
};

// The ui/keys.h code of a key name as scripts spell it (case-insensitive), -1 if unknown.
int key_code(const std::string& name);

// Parses a script's text; `file` names it in messages ("events.txt:3: ..."). Bad lines fail.
StatusOr<std::vector<ScriptEvent>> parse_event_script(const std::string& text, const std::string& file);
// Reads and parses a script file.
StatusOr<std::vector<ScriptEvent>> read_event_script(const std::string& path);

// The input state a script holds in one frame.
struct ScriptedInput {
  bool pointer_set = false;  // false until the script first moves the pointer
  double x = 0.0, y = 0.0;
  bool buttons[3] = {false, false, false};
  Mods mods;
  int key_down = -1;     // a key pressed this frame
  int key_up = -1;       // a key released this frame
  double wheel = 0.0;    // wheel clicks this frame
};

// Plays a script one frame at a time.
class EventPlayer {
 public:
  explicit EventPlayer(std::vector<ScriptEvent> events);
  // Frames the whole script takes.
  int total_frames() const { return total_frames_; }
  bool done() const { return next_ >= events_.size(); }
  // The input for the next frame (after the end: the last state, nothing pressed anew).
  ScriptedInput next_frame();

 private:
  std::vector<ScriptEvent> events_;
  std::size_t next_ = 0;  // the event being played
  int frame_in_event_ = 0;
  int total_frames_ = 0;
  ScriptedInput state_;
  Mods held_;  // the modifiers of the last `down`, until its `up`
};

}  // namespace untangle::app

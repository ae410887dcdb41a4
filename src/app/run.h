#pragma once
// The two ways the editor runs: in a GLFW window, or headless on OSMesa. Both run the same frame
// loop (frame_loop.h) with the same flags; only the surface and the real input differ.
#include <string>
#include <vector>

#include "app/event_script.h"

namespace untangle::app {

struct RunOptions {
  std::string file;        // opened at start ("" : nothing, or the default character)
  bool headless = false;
  int frames = 0;          // > 0: at least this many frames (a script always plays to its end)
  // > 0: and for at least this long (wall time), whatever the frame rate, then the run ends as
  // one with frames does: for input from outside the process (xdotool), which takes its own time.
  double seconds = 0.0;
  std::string screenshot;  // the last frame as PNG
  bool play = false;       // press Play once the file is open
  int width = 1280, height = 800;
  std::string state_dir;   // autosave and recent files
  int steps_per_frame = 0;  // > 0: the solver's steps per frame
  std::string interpolate_to;  // interpolate from FILE's pose to this file's pose
  std::string select;       // select this joint (by name)
  std::vector<std::string> pins;  // pin these joints (by name)
  double mouse_x = -1.0, mouse_y = -1.0;  // the pointer starts here (>= 0), e.g. to show a hover
  std::string asset_dir;     // the built-in assets (the "Poses" menu looks here after ./assets)
  std::vector<ScriptEvent> events;  // --events: scripted input, one event after another
  bool has_events = false;          // --events was given (a window then closes when it ends)
  std::string save_pose;     // the edited pose as glTF after the last frame
  std::string joints_json;   // each joint's pixel position in the first frame
};

// Both return the process exit code and print what went wrong to stderr.
int run_headless(const RunOptions& options);
int run_window(const RunOptions& options);

// Sets ImGui's key map to the GLFW codes of ui/keys.h (what the GLFW backend also does), for the
// headless loop and tests that feed keys themselves.
void map_keys_like_glfw();

}  // namespace untangle::app

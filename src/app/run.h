#pragma once
// The two ways the editor runs: in a GLFW window, or headless on OSMesa (same frame loop).
#include <string>
#include <vector>

namespace untangle::app {

struct RunOptions {
  std::string file;        // opened at start ("" : nothing, or the default character)
  bool headless = false;
  int frames = 0;          // > 0: stop after this many frames (headless needs it)
  std::string screenshot;  // the last frame as PNG
  bool play = false;       // press Play once the file is open
  int width = 1280, height = 800;
  std::string state_dir;   // autosave and recent files
  int steps_per_frame = 0;  // > 0: the solver's steps per frame
  std::string interpolate_to;  // headless: interpolate from FILE's pose to this file's pose
  std::string select;       // headless: select this joint (by name)
  std::vector<std::string> pins;  // headless: pin these joints (by name)
  double mouse_x = -1.0, mouse_y = -1.0;  // headless: the mouse rests here (>= 0), e.g. to show a hover
  std::string asset_dir;     // the built-in assets (the "Poses" menu looks here after ./assets)
};

// Both return the process exit code and print what went wrong to stderr.
int run_headless(const RunOptions& options);
int run_window(const RunOptions& options);

// Sets ImGui's key map to the GLFW codes of ui/keys.h (what the GLFW backend also does), for the
// headless loop and tests that feed keys themselves.
void map_keys_like_glfw();

}  // namespace untangle::app

// untangle: the desktop editor. `untangle [FILE]` opens a window; `untangle --headless --frames N
// --screenshot out.png [--play] [FILE]` runs the same frame loop on OSMesa and writes the last frame.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/run.h"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: untangle [FILE.glb]\n"
               "       untangle --headless --frames N --screenshot out.png [--play] [--size WxH] [FILE.glb]\n"
               "         [--steps-per-frame N] [--interpolate B.glb] [--select JOINT] [--pin JOINT]...\n"
               "         [--mouse X,Y]\n");
  return 2;
}

// $UNTANGLE_STATE_DIR, else $XDG_STATE_HOME/untangle, else ~/.local/state/untangle.
std::string state_dir() {
  if (const char* d = std::getenv("UNTANGLE_STATE_DIR")) return d;
  if (const char* x = std::getenv("XDG_STATE_HOME"); x && *x) return std::string(x) + "/untangle";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.local/state/untangle";
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  untangle::app::RunOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--headless") {
      options.headless = true;
    } else if (arg == "--frames" && i + 1 < argc) {
      options.frames = std::atoi(argv[++i]);
    } else if (arg == "--screenshot" && i + 1 < argc) {
      options.screenshot = argv[++i];
    } else if (arg == "--steps-per-frame" && i + 1 < argc) {
      options.steps_per_frame = std::atoi(argv[++i]);
    } else if (arg == "--interpolate" && i + 1 < argc) {
      options.interpolate_to = argv[++i];
    } else if (arg == "--select" && i + 1 < argc) {
      options.select = argv[++i];
    } else if (arg == "--pin" && i + 1 < argc) {
      options.pins.push_back(argv[++i]);
    } else if (arg == "--mouse" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%lf,%lf", &options.mouse_x, &options.mouse_y) != 2) return usage();
    } else if (arg == "--play") {
      options.play = true;
    } else if (arg == "--size" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%dx%d", &options.width, &options.height) != 2 || options.width <= 0 ||
          options.height <= 0)
        return usage();
    } else if (arg == "--help" || arg == "-h" || (!arg.empty() && arg[0] == '-')) {
      return usage();
    } else if (options.file.empty()) {
      options.file = arg;
    } else {
      return usage();
    }
  }
  if (options.file.empty()) {
    // The default character in a tangled pose, ready for Play: from the project root, else from
    // the source tree this binary was built from; the benchmark pose beside the project otherwise.
    const char* candidates[] = {"assets/poses/legs_crossed.glb", UNTANGLE_ASSET_DIR "/poses/legs_crossed.glb",
                                "../shared/bench/unfold/pose_000.glb"};
    for (const char* candidate : candidates) {
      std::error_code ec;
      if (std::filesystem::exists(candidate, ec)) {
        options.file = candidate;
        break;
      }
    }
  }
  options.state_dir = state_dir();
  options.asset_dir = UNTANGLE_ASSET_DIR;
  if (options.headless) {
    if (options.frames <= 0) options.frames = 1;
    return untangle::app::run_headless(options);
  }
  return untangle::app::run_window(options);
}

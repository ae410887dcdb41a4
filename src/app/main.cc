// untangle: the desktop editor. `untangle [FILE]` opens a window; `untangle --headless --frames N
// --screenshot out.png [--play] [FILE]` runs the same frame loop on OSMesa and writes the last frame.
// Every other flag works in both (frame_loop.h); --events plays scripted input (event_script.h).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/run.h"
#include "app/strict_number.h"
#include "core/process_memory.h"

namespace {

// --seconds past an hour is a mistake, not a wait.
constexpr double kMaxSeconds = 3600.0;

const char kUsage[] =
    "usage: untangle [FLAGS] [FILE.glb]             the editor in a window\n"
    "       untangle --headless [FLAGS] [FILE.glb]  the same frame loop offscreen (OSMesa)\n"
    "flags (all work in both modes):\n"
    "  --size WxH             window size in pixels (default 1280x800)\n"
    "  --frames N             run at least N frames (headless default 1; a window runs until closed)\n"
    "  --seconds S            run at least S seconds of wall time too (0 to 3600), for outside input\n"
    "  --screenshot OUT.png   the last frame as PNG\n"
    "  --events FILE          scripted input, one event a line (a window closes when it ends):\n"
    "                           move X Y | down BUTTON [MODS] | up BUTTON | key NAME [MODS]\n"
    "                           drag X1 Y1 X2 Y2 FRAMES [MODS] | wheel CLICKS | wait FRAMES\n"
    "                         BUTTON left|middle|right; MODS ctrl, shift, alt, super joined by '+';\n"
    "                         X Y pixels from the window's top left at --size; '#' comments\n"
    "  --save-pose OUT.glb    the edited pose after the last frame\n"
    "  --joints-json OUT.json each joint's pixel position in the first frame: {\"Name\": [x, y], ...}\n"
    "  --play                 press Play once the file is open\n"
    "  --steps-per-frame N    solver steps per frame\n"
    "  --interpolate B.glb    interpolate from FILE's pose to B's\n"
    "  --select JOINT         select a joint;  --pin JOINT (repeatable) pin one\n"
    "  --mouse X,Y            the pointer starts here\n"
    "exit codes: 0 done, 2 bad arguments, input file or output, 3 no display or OpenGL\n";

int usage(const std::string& problem) {
  if (!problem.empty()) std::fprintf(stderr, "untangle: %s\n", problem.c_str());
  std::fputs(kUsage, stderr);
  return 2;
}

// $UNTANGLE_STATE_DIR, else $XDG_STATE_HOME/untangle, else ~/.local/state/untangle.
std::string state_dir() {
  if (const char* d = std::getenv("UNTANGLE_STATE_DIR")) return d;
  if (const char* x = std::getenv("XDG_STATE_HOME"); x && *x) return std::string(x) + "/untangle";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.local/state/untangle";
  return "";
}

// "AxB" with both parts whole numbers; false otherwise.
bool parse_pair(const std::string& text, char separator, std::string* a, std::string* b) {
  const std::size_t at = text.find(separator);
  if (at == std::string::npos) return false;
  *a = text.substr(0, at);
  *b = text.substr(at + 1);
  return true;
}

// The default character in a tangled pose, ready for Play: from the project root, else from the
// source tree this binary was built from; the benchmark pose beside the project otherwise.
std::string default_file() {
  const char* candidates[] = {"assets/poses/legs_crossed.glb", UNTANGLE_ASSET_DIR "/poses/legs_crossed.glb",
                              "../shared/bench/unfold/pose_000.glb"};
  for (const char* candidate : candidates) {
    std::error_code ec;
    if (std::filesystem::exists(candidate, ec)) return candidate;
  }
  return "";
}

// Fills options from argv; "" when all is well, else what is wrong.
// A bad event script is named with its line, and the usage text would only bury that: *script_error.
std::string parse_args(int argc, char** argv, untangle::app::RunOptions& options, bool* help, bool* script_error) {
  using untangle::app::parse_double;
  using untangle::app::parse_int;
  std::string events_path;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    const std::string value = has_value ? argv[i + 1] : "";
    std::string a, b;
    if (arg == "--help" || arg == "-h") {
      *help = true;
      return "";
    } else if (arg == "--headless") {
      options.headless = true;
      continue;
    } else if (arg == "--play") {
      options.play = true;
      continue;
    } else if (arg.size() > 1 && arg[0] == '-' && !has_value) {
      return arg == "--frames" || arg == "--seconds" || arg == "--size" || arg == "--events" || arg == "--screenshot" ||
                     arg == "--save-pose" || arg == "--joints-json" || arg == "--steps-per-frame" ||
                     arg == "--interpolate" || arg == "--select" || arg == "--pin" || arg == "--mouse"
                 ? arg + " needs a value"
                 : "unknown flag " + arg;
    } else if (arg == "--frames") {
      if (!parse_int(value, &options.frames) || options.frames < 1) return "--frames wants a whole number >= 1, got '" + value + "'";
    } else if (arg == "--seconds") {
      if (!parse_double(value, &options.seconds) || !(options.seconds >= 0.0) || options.seconds > kMaxSeconds)
        return "--seconds wants a number of seconds from 0 to 3600, got '" + value + "'";
    } else if (arg == "--steps-per-frame") {
      if (!parse_int(value, &options.steps_per_frame) || options.steps_per_frame < 1)
        return "--steps-per-frame wants a whole number >= 1, got '" + value + "'";
    } else if (arg == "--size") {
      if (!parse_pair(value, 'x', &a, &b) || !parse_int(a, &options.width) || !parse_int(b, &options.height) ||
          options.width < 1 || options.height < 1 || options.width > 16384 || options.height > 16384)
        return "--size wants WxH in pixels (1..16384), got '" + value + "'";
    } else if (arg == "--mouse") {
      if (!parse_pair(value, ',', &a, &b) || !parse_double(a, &options.mouse_x) || !parse_double(b, &options.mouse_y) ||
          options.mouse_x < 0.0 || options.mouse_y < 0.0)
        return "--mouse wants X,Y in pixels (>= 0), got '" + value + "'";
    } else if (arg == "--screenshot") {
      options.screenshot = value;
    } else if (arg == "--events") {
      events_path = value;
    } else if (arg == "--save-pose") {
      options.save_pose = value;
    } else if (arg == "--joints-json") {
      options.joints_json = value;
    } else if (arg == "--interpolate") {
      options.interpolate_to = value;
    } else if (arg == "--select") {
      options.select = value;
    } else if (arg == "--pin") {
      options.pins.push_back(value);
    } else if (!arg.empty() && arg[0] == '-') {
      return "unknown flag " + arg;
    } else if (options.file.empty()) {
      options.file = arg;
      continue;
    } else {
      return "one file at a time (got '" + options.file + "' and '" + arg + "')";
    }
    ++i;  // the flag's value
  }
  if (!events_path.empty()) {
    auto events = untangle::app::read_event_script(events_path);
    if (!events.is_ok()) {
      *script_error = true;
      return events.status().message();
    }
    options.events = std::move(*events);
    options.has_events = true;
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  untangle::keep_freed_memory();
  untangle::app::RunOptions options;
  bool help = false, script_error = false;
  const std::string problem = parse_args(argc, argv, options, &help, &script_error);
  if (help) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (!problem.empty() && script_error) {
    std::fprintf(stderr, "untangle: %s\n", problem.c_str());
    return 2;
  }
  if (!problem.empty()) return usage(problem);
  if (options.file.empty()) options.file = default_file();
  options.state_dir = state_dir();
  options.asset_dir = UNTANGLE_ASSET_DIR;
  return options.headless ? untangle::app::run_headless(options) : untangle::app::run_window(options);
}

#include "cli/options.h"

#include <cstdlib>

namespace untangle::cli {

namespace {
bool parse_number(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && !text.empty();
}
}  // namespace

const char* usage() {
  return "usage: untangle-cli <command> [options]\n"
         "  unfold POSE.glb -o MOTION.glb             unfold a tangled pose into a collision-free motion\n"
         "  interpolate A.glb B.glb -o MOTION.glb     collision-free motion from pose A to pose B\n"
         "  verify MOTION.glb                         check every instant of every animation for penetration\n"
         "  info FILE.glb                             joints, capsules, pairs, energy and clearance\n"
         "  export-vtk MOTION.glb -o DIR              each frame's capsules and skinned surface as .vtp, plus DIR/motion.pvd\n"
         "  make-character -o FILE.glb                generate the default character (mesh, skin, capsules, limits)\n"
         "  make-poses CHARACTER.glb SCRIPT.txt -o DIR walk each pose of the script; write the tangled ones as DIR/NAME.glb\n"
         "options:\n"
         "  -o, --output FILE   where to write (replaced atomically; nothing is written on failure)\n"
         "  --json              print a one-line JSON summary\n"
         "  --fps N             frame rate of the written motion (default 30)\n"
         "  --speed R           joint-space speed of the written motion in rad/s (default 1.5)\n"
         "  --no-smooth         write the raw solver path instead of the smoothed one\n"
         "  --pin JOINT         keep JOINT's world position fixed (repeatable)\n"
         "  --max-steps N       solver step limit\n"
         "  --limits FILE.json  joint limits that win over the file's and the human defaults:\n"
         "                      {\"JointName\": [[xlo, xhi], [ylo, yhi], [zlo, zhi]], ...} in degrees (rest . Rz . Ry . Rx)\n"
         "exit: 0 done, 1 verify found a penetration, 2 bad input, 3 the solver did not reach its goal\n";
}

std::optional<Options> parse_options(int argc, char** argv, std::string& error) {
  Options o;
  if (argc < 2) {
    error = "no command given";
    return std::nullopt;
  }
  o.command = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string word = argv[i];
    auto value = [&](const char* what) -> std::optional<std::string> {
      if (i + 1 >= argc) {
        error = word + " needs " + what;
        return std::nullopt;
      }
      return std::string(argv[++i]);
    };
    auto number = [&](double& out, double lo, const char* what) {
      const auto v = value(what);
      if (!v) return false;
      if (!parse_number(*v, out) || !(out > lo)) {
        error = word + " takes " + what + ", not '" + *v + "'";
        return false;
      }
      return true;
    };
    if (word == "-o" || word == "--output") {
      const auto v = value("a file name");
      if (!v) return std::nullopt;
      o.output = *v;
    } else if (word == "--json") {
      o.json = true;
    } else if (word == "--no-smooth") {
      o.smooth = false;
    } else if (word == "--fps") {
      if (!number(o.fps, 0.0, "a positive frame rate")) return std::nullopt;
    } else if (word == "--speed") {
      if (!number(o.speed, 0.0, "a positive speed in rad/s")) return std::nullopt;
    } else if (word == "--max-steps") {
      double steps = 0;
      if (!number(steps, 0.0, "a positive step count")) return std::nullopt;
      o.max_steps = static_cast<int>(steps);
    } else if (word == "--limits") {
      const auto v = value("a JSON file of joint limits");
      if (!v) return std::nullopt;
      o.limits_file = *v;
    } else if (word == "--pin") {
      const auto v = value("a joint name");
      if (!v) return std::nullopt;
      o.pins.push_back(*v);
    } else if (!word.empty() && word[0] == '-') {
      error = "unknown option " + word;
      return std::nullopt;
    } else {
      o.inputs.push_back(word);
    }
  }
  return o;
}

}  // namespace untangle::cli

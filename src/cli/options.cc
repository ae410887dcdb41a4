#include "cli/options.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace untangle::cli {

namespace {

// The ranges of the numeric options. Beyond them a value is a typo or an attack, not a wish: 240
// frames a second is past any display, 0.01 rad/s would write days of frames for one motion,
// 100 rad/s turns a limb round 16 times a second, and a million solver steps take minutes.
constexpr double kMinFps = 1.0;
constexpr double kMaxFps = 240.0;
constexpr double kMinSpeed = 0.01;  // rad/s
constexpr double kMaxSpeed = 100.0;
// --until-clear: a tenth of a millimetre up to a metre; beyond that no body gets there.
constexpr double kMinUntilClearMm = 0.1;
constexpr double kMaxUntilClearMm = 1000.0;
constexpr long long kMinMaxSteps = 1;
constexpr long long kMaxMaxSteps = 1000000;
constexpr double kMinMarginMm = 0.0;
constexpr double kMaxMarginMm = 100.0;
// How far the limits may be raised (README "Limits and safety"). Past these the int counts and
// the memory they imply stop making sense on one machine; a day is longer than any batch wants.
constexpr long long kMaxMaxJoints = 100000;
constexpr long long kMaxMaxKeys = 100000000;
constexpr long long kMaxMaxPairs = 100000000;
constexpr long long kMaxVerifyBudget = 1000000000;
constexpr double kMinTimeLimit = 0.1;     // seconds
constexpr double kMaxTimeLimit = 86400.0;
// import-bvh: from micrometres to kilometres per unit, and radii from a tenth to ten times human.
constexpr double kMinScale = 1e-6;
constexpr double kMaxScale = 1000.0;
constexpr double kMinRadiusScale = 0.1;
constexpr double kMaxRadiusScale = 10.0;

// A decimal number as people write it: optional sign, digits with at most one point, optional
// exponent. strtod alone would also take "inf", "nan", hex floats and leading blanks.
bool is_decimal(const std::string& text) {
  size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  size_t digits = 0;
  bool point = false;
  for (; i < text.size(); ++i) {
    if (std::isdigit(static_cast<unsigned char>(text[i]))) {
      ++digits;
    } else if (text[i] == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (digits == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    const size_t exponent_start = i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    if (i == exponent_start) return false;
  }
  return i == text.size();
}

bool parse_real(const std::string& text, double& out) {
  if (!is_decimal(text)) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
}

// Digits only (an optional '+'): "1e6", "0.5" and "10.0" are not how a count is written.
bool parse_integer(const std::string& text, long long& out) {
  const char* begin = text.c_str() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const char* end = text.c_str() + text.size();
  if (begin == end || !std::isdigit(static_cast<unsigned char>(*begin))) return false;
  const auto [at, error] = std::from_chars(begin, end, out);
  return error == std::errc() && at == end;
}

std::string number_text(double v) {
  std::string s = std::to_string(v);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

const char* usage() {
  return "usage: untangle-cli <command> [options]\n"
         "  unfold POSE.glb -o MOTION.glb             unfold a tangled pose into a collision-free motion\n"
         "  interpolate A.glb B.glb -o MOTION.glb     collision-free motion from pose A to pose B\n"
         "  verify MOTION.glb                         check every instant of every animation for penetration\n"
         "  info FILE.glb                             joints, capsules, pairs, energy and clearance\n"
         "  export-vtk MOTION.glb -o DIR              each frame's capsules and skinned surface as .vtp, plus DIR/motion.pvd\n"
         "  repair CLIP.glb -o FIXED.glb              remove self-penetration from a clip with the smallest change\n"
         "  import-bvh TAKE.bvh -o CHARACTER.glb      a motion-capture take as a character with capsules, the take as its animation\n"
         "  make-character -o FILE.glb [--fingers]    generate the default character (mesh, skin, capsules, limits);\n"
         "                                            --fingers: 65 joints in Mixamo's layout, skinned fingers, human limits\n"
         "  make-poses CHARACTER.glb SCRIPT.txt -o DIR walk each pose of the script; write the tangled ones as DIR/NAME.glb\n"
         "options:\n"
         "  -o, --output FILE   where to write (replaced atomically; nothing is written on failure)\n"
         "  --json              print a one-line JSON summary\n"
         "  --fps N             frame rate of the written motion, 1 to 240 (default 30)\n"
         "  --speed R           joint-space speed of the written motion in rad/s, 0.01 to 100 (default 1.5)\n"
         "  --no-smooth         write the raw solver path instead of the smoothed one\n"
         "  --pin JOINT         keep JOINT's world position fixed (repeatable)\n"
         "  --max-steps N       solver step limit, an integer from 1 to 1000000\n"
         "  --until-clear MM    unfold: stop as soon as every pair is clear by MM millimetres (0.1 to 1000)\n"
         "                      instead of unfolding fully\n"
         "  --limits FILE.json  joint limits that win over the file's and the human defaults:\n"
         "                      {\"JointName\": [[xlo, xhi], [ylo, yhi], [zlo, zhi]], ...} in degrees (rest . Rz . Ry . Rx)\n"
         "  --margin MM         repair: the clearance every pair keeps at every instant, 0 to 100 (default 2)\n"
         "  --animation NAME    repair: the clip to repair (default: the file's only clip)\n"
         "  --all               repair: every clip of the file\n"
         "  --scale S           import-bvh: metres per BVH unit (default: the unit that makes the body 1.2-2.2 m tall)\n"
         "  --radius-scale R    import-bvh: every capsule radius times R, 0.1 to 10 (default 1)\n"
         "  --like FILE.glb     import-bvh: capsule radii from that character's joints of the same names\n"
         "limits (past an input limit: exit 2; past a budget: exit 3; each message names its flag):\n"
         "  --max-joints N      joints of the character's skins, up to 100000 (default 1000)\n"
         "  --max-keys N        animation key times read (over all animations) or frames written (default 20000)\n"
         "  --max-pairs N       capsule pairs the energy sums over (default 50000)\n"
         "  --time-limit S      seconds of wall time for unfold, interpolate or verify, 0.1 to 86400 (default 600)\n"
         "  --verify-budget N   poses verify may evaluate between two keys before it gives up (default 20000)\n"
         "exit: 0 done, 1 verify found a penetration, 2 bad input, 3 the solver did not reach its goal or a budget\n"
         "      ran out (verify then decided nothing: neither clean nor a penetration)\n";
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
    // A real number within [lo, hi]; the message names the option, the range and the unit.
    auto real_in = [&](double& out, double lo, double hi, const std::string& unit) {
      const auto v = value(("a number in [" + number_text(lo) + ", " + number_text(hi) + "] " + unit).c_str());
      if (!v) return false;
      double x = 0.0;
      if (!parse_real(*v, x) || x < lo || x > hi) {
        error = word + " takes a number in [" + number_text(lo) + ", " + number_text(hi) + "] " + unit + ", not '" +
                *v + "'";
        return false;
      }
      out = x;
      return true;
    };
    // An integer within [lo, hi], written as digits.
    auto integer_in = [&](int& out, long long lo, long long hi) {
      const std::string range = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
      const auto v = value(range.c_str());
      if (!v) return false;
      long long x = 0;
      if (!parse_integer(*v, x) || x < lo || x > hi) {
        error = word + " takes " + range + ", not '" + *v + "'";
        return false;
      }
      out = static_cast<int>(x);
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
      if (!real_in(o.fps, kMinFps, kMaxFps, "(frames per second)")) return std::nullopt;
    } else if (word == "--speed") {
      if (!real_in(o.speed, kMinSpeed, kMaxSpeed, "(rad/s)")) return std::nullopt;
    } else if (word == "--until-clear") {
      if (!real_in(o.until_clear_mm, kMinUntilClearMm, kMaxUntilClearMm, "(millimetres)")) return std::nullopt;
    } else if (word == "--max-steps") {
      const std::string range = "an integer in [" + std::to_string(kMinMaxSteps) + ", " + std::to_string(kMaxMaxSteps) + "]";
      const auto v = value(range.c_str());
      if (!v) return std::nullopt;
      long long steps = 0;
      if (!parse_integer(*v, steps) || steps < kMinMaxSteps || steps > kMaxMaxSteps) {
        error = word + " takes " + range + ", not '" + *v + "'";
        return std::nullopt;
      }
      o.max_steps = static_cast<int>(steps);
    } else if (word == "--margin") {
      if (!real_in(o.margin_mm, kMinMarginMm, kMaxMarginMm, "(millimetres)")) return std::nullopt;
    } else if (word == "--animation") {
      const auto v = value("an animation name");
      if (!v) return std::nullopt;
      o.animation = *v;
    } else if (word == "--all") {
      o.all_animations = true;
      if (!integer_in(o.max_steps, kMinMaxSteps, kMaxMaxSteps)) return std::nullopt;
    } else if (word == "--max-joints") {
      if (!integer_in(o.max_joints, 1, kMaxMaxJoints)) return std::nullopt;
    } else if (word == "--max-keys") {
      if (!integer_in(o.max_keys, 1, kMaxMaxKeys)) return std::nullopt;
    } else if (word == "--max-pairs") {
      if (!integer_in(o.max_pairs, 1, kMaxMaxPairs)) return std::nullopt;
    } else if (word == "--verify-budget") {
      if (!integer_in(o.verify_budget, 1, kMaxVerifyBudget)) return std::nullopt;
    } else if (word == "--time-limit") {
      if (!real_in(o.time_limit, kMinTimeLimit, kMaxTimeLimit, "(seconds)")) return std::nullopt;
    } else if (word == "--scale") {
      if (!real_in(o.scale, kMinScale, kMaxScale, "(metres per unit)")) return std::nullopt;
    } else if (word == "--radius-scale") {
      if (!real_in(o.radius_scale, kMinRadiusScale, kMaxRadiusScale, "(times the human radii)")) return std::nullopt;
    } else if (word == "--fingers") {
      o.fingers = true;
    } else if (word == "--like") {
      const auto v = value("a character file");
      if (!v) return std::nullopt;
      o.like = *v;
    } else if (word == "--limits") {
      const auto v = value("a JSON file of joint limits");
      if (!v) return std::nullopt;
      o.limits_file = *v;
    } else if (word == "--pin") {
      const auto v = value("a joint name");
      if (!v) return std::nullopt;
      // The same joint pinned twice is one pin: a second row in the constraints would only be
      // repeated work (and rounding).
      if (std::find(o.pins.begin(), o.pins.end(), *v) == o.pins.end()) o.pins.push_back(*v);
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

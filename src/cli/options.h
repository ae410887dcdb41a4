#pragma once
// Command-line words of untangle-cli: positional arguments and the flags every subcommand shares.
#include <optional>
#include <string>
#include <vector>

#include "io/character.h"

namespace untangle::cli {

// Every file untangle-cli writes is made from its inputs and is made again by running the command
// again: it is replaced atomically, without waiting for the disk (io::Durability).
constexpr io::Durability kOutputDurability = io::Durability::kRenamed;

struct Options {
  std::string command;
  std::vector<std::string> inputs;  // positional arguments after the command
  std::string output;               // -o / --output
  bool json = false;                // --json: one-line JSON summary on stdout
  bool smooth = true;               // --no-smooth keeps the raw solver path
  double fps = 30.0;                // --fps
  double speed = 1.5;               // --speed, radians per second of joint-space motion
  int max_steps = 0;                // --max-steps, 0 = the solver's default
  double until_clear_mm = 0.0;      // --until-clear MM: unfold stops once every pair is this clear (0: fully)
  std::vector<std::string> pins;    // --pin JOINT (repeatable): hold that joint where it starts
  std::string limits_file;          // --limits FILE.json: per-joint limits that win over the file's
  double margin_mm = 2.0;           // --margin MM: repair keeps every pair at least this far apart
  std::string animation;            // --animation NAME: the clip repair works on
  bool all_animations = false;      // --all: repair every clip of the file
  // Limits (README "Limits and safety"): past an input limit the command exits 2, past a budget 3.
  int max_joints = io::LoadLimits::kDefaultMaxJoints;  // --max-joints: distinct joints of the character's skins
  int max_keys = io::LoadLimits::kDefaultMaxKeys;      // --max-keys: animation key times in the file
  int max_pairs = 50000;            // --max-pairs: capsule pairs the energy sums over
  double time_limit = 600.0;        // --time-limit: seconds of wall time for the solver or verify
  int verify_budget = 20000;        // --verify-budget: poses verify evaluates between two keys
  double scale = 0.0;               // --scale S: import-bvh, metres per file unit (0: from the height)
  double radius_scale = 1.0;        // --radius-scale R: import-bvh, every capsule radius times R
  std::string like;                 // --like CHARACTER.glb: import-bvh, radii from its same-named joints
  bool fingers = false;             // --fingers: make-character, the 65-joint Mixamo layout with fingers
};

// Parses argv; on a bad word returns nullopt and fills `error` with a sentence.
std::optional<Options> parse_options(int argc, char** argv, std::string& error);

const char* usage();

}  // namespace untangle::cli

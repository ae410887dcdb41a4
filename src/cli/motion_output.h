#pragma once
// Shared by the solving subcommands: load a pose and make sure it is clear, turn a raw solver
// path into the written motion (smoothed, checked as glTF plays it), and write it.
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "cli/options.h"
#include "core/status.h"
#include "io/character.h"
#include "rig/body.h"
#include "solver/constraints.h"
#include "solver/path_metrics.h"

namespace untangle::cli {

struct LoadedPose {
  io::Character character;
  rig::Body body;
};

// Loads `path` (with the --limits file of `options`, if any); fails naming the file when it cannot
// be read.
StatusOr<io::Character> load_character_with_limits(const std::string& path, const Options& options,
                                                   const io::LoadParts& parts = {});

// load_character_with_limits, and builds the body.
StatusOr<LoadedPose> load_pose(const std::string& path, const Options& options, const io::LoadParts& parts = {});

// Fails, naming the file, when the body has no pair or the loaded pose already has two capsules
// touching or overlapping.
Status require_clear_start(const LoadedPose& loaded);

// load_pose, then require_clear_start.
StatusOr<LoadedPose> load_clear_pose(const std::string& path, const Options& options, const io::LoadParts& parts = {});

// Checks that `q` of `path` is clear, naming the two closest segments if not.
Status require_clear(const LoadedPose& loaded, const VecX& q, const std::string& path);

// --pin names as pins at each joint's position in pose q.
StatusOr<std::vector<solver::Pin>> pins_from_names(const LoadedPose& loaded, const std::vector<std::string>& names,
                                                  const VecX& q);

struct WrittenMotion {
  int frames = 0;
  double min_clearance = 0.0;  // along the written motion, every instant (certified check)
  bool smoothed = false;
  solver::PathMetrics metrics;
  double smooth_seconds = 0.0, check_seconds = 0.0, write_seconds = 0.0;
};

// Smooths (unless --no-smooth or pins), checks the motion as it will play, writes it atomically.
StatusOr<WrittenMotion> write_motion(const LoadedPose& loaded, const std::vector<VecX>& raw_path,
                                     const Options& options, const std::vector<rig::Pin>& pins,
                                     const std::string& animation_name);

// The --time-limit as the solver's keep_going: true until options.time_limit seconds after `start`.
std::function<bool()> within_time_limit(const Options& options, std::chrono::steady_clock::time_point start);

// "... stopped at the time limit of 600 s (--time-limit S raises it)", the tail of a budget message.
std::string time_limit_words(const Options& options);

// "LeftForeArm and RightHand"
std::string pair_name(const rig::Body& body, int pair);

}  // namespace untangle::cli

#include "cli/motion_output.h"

#include <cstdio>
#include <sstream>

#include "rig/forward_kinematics.h"
#include "solver/certify.h"
#include "solver/energy.h"
#include "solver/output_motion.h"

namespace untangle::cli {

std::string pair_name(const rig::Body& body, int pair) {
  if (pair < 0 || pair >= static_cast<int>(body.pairs.size())) return "(no pair)";
  return body.segments[body.pairs[pair].a].name + " and " + body.segments[body.pairs[pair].b].name;
}

Status require_clear(const LoadedPose& loaded, const VecX& q, const std::string& path) {
  const solver::EnergySample s = solver::RepulsiveEnergy(loaded.character.skeleton, loaded.body).evaluate(q);
  if (s.min_clearance > 0.0) return Status::ok();
  std::ostringstream m;
  m << path << ": the pose already intersects: " << pair_name(loaded.body, s.closest_pair) << " overlap by "
    << -s.min_clearance * 1000.0 << " mm; untangling starts from an intersection-free pose";
  return invalid_input(m.str());
}

StatusOr<io::Character> load_character_with_limits(const std::string& path, const Options& options,
                                                   const io::LoadParts& parts) {
  std::vector<io::LimitOverride> limits;
  if (!options.limits_file.empty()) {
    auto read = io::read_limits_file(options.limits_file);
    if (!read.is_ok()) return read.status();
    limits = std::move(*read);
  }
  io::LoadLimits bounds;
  bounds.max_joints = options.max_joints;
  bounds.max_keys = options.max_keys;
  return io::load_character(path, limits, bounds, parts);
}

StatusOr<LoadedPose> load_pose(const std::string& path, const Options& options, const io::LoadParts& parts) {
  StatusOr<io::Character> character = load_character_with_limits(path, options, parts);
  if (!character.is_ok()) return character.status();
  LoadedPose loaded{std::move(character.value()), {}};
  loaded.body = rig::build_body(loaded.character.skeleton);
  // Every energy evaluation (the solver's steps, verify's instants) sums over the pairs.
  if (loaded.body.pairs.size() > static_cast<size_t>(options.max_pairs))
    return invalid_input(path + ": its capsules make " + std::to_string(loaded.body.pairs.size()) +
                         " pairs, more than the " + std::to_string(options.max_pairs) +
                         " Untangle takes (the pair limit; --max-pairs N raises it)");
  return loaded;
}

Status require_clear_start(const LoadedPose& loaded) {
  const std::string& path = loaded.character.path;
  if (loaded.body.pairs.empty())
    return invalid_input(path + ": the skeleton gives no pair of capsules that could collide");
  return require_clear(loaded, loaded.character.pose, path);
}

StatusOr<LoadedPose> load_clear_pose(const std::string& path, const Options& options, const io::LoadParts& parts) {
  StatusOr<LoadedPose> read = load_pose(path, options, parts);
  if (!read.is_ok()) return read.status();
  const Status clear = require_clear_start(*read);
  if (!clear.is_ok()) return clear;
  return read;
}

StatusOr<std::vector<solver::Pin>> pins_from_names(const LoadedPose& loaded, const std::vector<std::string>& names,
                                                  const VecX& q) {
  std::vector<solver::Pin> pins;
  const std::vector<Vec3> positions = rig::joint_positions(loaded.character.skeleton, q);
  for (const std::string& name : names) {
    const int j = loaded.character.skeleton.find(name);
    if (j < 0) return invalid_input("--pin " + name + ": " + loaded.character.path + " has no joint of that name");
    pins.push_back({j, positions[j]});
  }
  return pins;
}

std::function<bool()> within_time_limit(const Options& options, std::chrono::steady_clock::time_point start) {
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(options.time_limit));
  return [deadline] { return std::chrono::steady_clock::now() < deadline; };
}

std::string time_limit_words(const Options& options) {
  std::ostringstream m;
  m << "stopped at the time limit of " << options.time_limit << " s (--time-limit S raises it)";
  return m.str();
}

StatusOr<WrittenMotion> write_motion(const LoadedPose& loaded, const std::vector<VecX>& raw_path,
                                     const Options& options, const std::vector<rig::Pin>& pins,
                                     const std::string& animation_name) {
  solver::OutputMotionOptions output;
  output.fps = options.fps;
  output.speed = options.speed;
  output.smooth = options.smooth;
  output.pins = pins;
  using Clock = std::chrono::steady_clock;
  auto seconds_from = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const Clock::time_point smooth_start = Clock::now();
  solver::OutputMotion made = solver::shape_output_motion(loaded.character.skeleton, loaded.body, raw_path, output);
  const double smooth_seconds = seconds_from(smooth_start);
  const Clock::time_point check_start = Clock::now();
  solver::check_output_motion(loaded.character.skeleton, loaded.body, raw_path, output, made);
  const double check_seconds = seconds_from(check_start);
  // verify reads the file back under the same key limit, so a slow speed at a high frame rate is
  // refused here rather than written unreadable.
  if (made.motion.frames.size() > static_cast<size_t>(options.max_keys))
    return invalid_input(options.output + ": the motion would have " + std::to_string(made.motion.frames.size()) +
                         " frames, more than the " + std::to_string(options.max_keys) +
                         " keys Untangle takes (the key limit; --max-keys N raises it, a higher --speed or a lower --fps makes fewer)");
  // The check of the motion as it will play has the default budget per frame interval: a motion
  // grazing that closely is a budget stop (exit 3), not a bug.
  if (!made.ok && !made.check.decided())
    return Status(StatusCode::kSolverFailed,
                  options.output + ": the motion could not be certified between t = " +
                      std::to_string(made.check.stop_t0) + " and " + std::to_string(made.check.stop_t1) +
                      " s within the check's budget; nothing was written");
  if (!made.ok)
    return Status(StatusCode::kInternal, "the solver path failed its own check at frame time " +
                                             std::to_string(made.check.first_contact_time) + "; please report this");
  const Clock::time_point write_start = Clock::now();
  const Status saved =
      io::save_motion(loaded.character, made.motion, made.keys, animation_name, options.output, kOutputDurability);
  if (!saved.is_ok()) return saved;
  WrittenMotion written;
  written.smooth_seconds = smooth_seconds;
  written.check_seconds = check_seconds;
  written.write_seconds = seconds_from(write_start);
  written.frames = static_cast<int>(made.motion.frames.size());
  written.min_clearance = made.check.min_clearance;
  written.smoothed = made.smoothed;
  written.metrics = made.metrics;
  return written;
}

}  // namespace untangle::cli

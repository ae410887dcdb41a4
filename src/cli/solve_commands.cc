// untangle-cli unfold and interpolate.
#include <chrono>
#include <filesystem>
#include <sstream>

#include "cli/commands.h"
#include "cli/interpolate_run.h"
#include "cli/motion_output.h"
#include "cli/report.h"
#include "io/atomic_file.h"
#include "solver/interpolate.h"
#include "solver/unfold.h"

namespace untangle::cli {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Status require_output(const Options& options, int inputs) {
  if (static_cast<int>(options.inputs.size()) != inputs)
    return invalid_input(std::string(options.command) + " takes " + std::to_string(inputs) +
                         (inputs == 1 ? " input file" : " input files") + "; see untangle-cli --help");
  if (options.output.empty()) return invalid_input(options.command + ": say where to write the motion with -o FILE");
  // Before the solver runs, not after: a folder that is not there, a FIFO or a device.
  if (Status s = io::check_output_path(options.output); !s.is_ok()) return s;
  // The motion would replace the pose it starts from: refused, so that the input stays a pose.
  for (const std::string& input : options.inputs) {
    std::error_code ec;
    if (std::filesystem::equivalent(input, options.output, ec))
      return invalid_input(options.output + ": -o names the input " + input +
                           " itself; write the motion to another file (the input was left as it was)");
  }
  return Status::ok();
}

void describe_motion(Summary& s, const WrittenMotion& w) {
  s.set("frames", w.frames);
  s.set("min_clearance", w.min_clearance);
  s.set("path_length", w.metrics.length);
  s.set("sharpest_corner_deg", w.metrics.sharpest_corner);
  s.set("smoothed", w.smoothed);
}

}  // namespace

int run_unfold(const Options& options) {
  if (Status s = require_output(options, 1); !s.is_ok()) return report_error(s, options.json);
  const auto start = std::chrono::steady_clock::now();
  StatusOr<LoadedPose> loaded = load_clear_pose(options.inputs[0], options, io::kCapsulesOnly);
  if (!loaded.is_ok()) return report_error(loaded.status(), options.json);
  const io::Character& character = loaded->character;

  solver::UnfoldOptions unfold_options;
  if (options.max_steps > 0) unfold_options.max_steps = options.max_steps;
  unfold_options.until_clear = options.until_clear_mm / 1000.0;
  StatusOr<std::vector<solver::Pin>> pins = pins_from_names(*loaded, options.pins, character.pose);
  if (!pins.is_ok()) return report_error(pins.status(), options.json);
  unfold_options.pins = *pins;
  unfold_options.keep_going = within_time_limit(options, start);

  const solver::UnfoldResult result = solver::unfold(character.skeleton, loaded->body, character.pose, unfold_options);
  const double solve_seconds = seconds_since(start);
  Summary s;
  s.set("command", std::string("unfold"));
  s.set("steps", static_cast<int>(result.path.size()) - 1);
  s.set("energy_first", result.energy.front());
  s.set("energy_last", result.energy.back());
  s.set("stop_reason", std::string(solver::stop_reason_name(result.reason)));
  s.set("stop", solver::stop_reason_sentence(result.reason, unfold_options));
  s.set("min_clearance_last", result.clearance.back());
  s.set("route", std::string("unfold"));
  if (result.reason == solver::StopReason::kStuck || result.reason == solver::StopReason::kIterationCap ||
      result.reason == solver::StopReason::kStopped) {
    s.set("ok", false);
    s.set("seconds", solve_seconds);
    std::ostringstream m;
    m << options.inputs[0] << ": unfolding "
      << (result.reason == solver::StopReason::kStopped ? time_limit_words(options)
                                                         : "stopped (" + std::string(solver::stop_reason_name(result.reason)) + ")")
      << " after " << result.path.size() - 1 << " steps with the energy at " << result.energy.back() << " (from "
      << result.energy.front() << "); nothing was written";
    s.set("error", m.str());
    std::fprintf(stderr, "untangle-cli: %s\n", m.str().c_str());
    return report(s, m.str(), options.json, kExitSolverFailed);
  }
  StatusOr<WrittenMotion> written = write_motion(*loaded, result.path, options, unfold_options.pins, "unfold");
  if (!written.is_ok()) return report_error(written.status(), options.json);
  s.set("ok", true);
  s.set("seconds", seconds_since(start));
  s.set("solver_seconds", solve_seconds);
  describe_motion(s, *written);
  std::ostringstream human;
  human << "unfolded " << options.inputs[0] << " in " << result.path.size() - 1 << " steps ("
        << solver::stop_reason_name(result.reason) << "): energy " << result.energy.front() << " -> "
        << result.energy.back() << ", min clearance " << written->min_clearance * 1000.0 << " mm; wrote "
        << written->frames << " frames to " << options.output;
  return report(s, human.str(), options.json, kExitOk);
}

StatusOr<InterpolateRun> interpolate_and_write(const Options& options, std::chrono::steady_clock::time_point start) {
  if (Status s = require_output(options, 2); !s.is_ok()) return s;
  StatusOr<LoadedPose> a = load_pose(options.inputs[0], options, io::kCapsulesOnly);
  if (!a.is_ok()) return a.status();
  // Both poses are judged on A's capsules. Only once B is known to be A's character (so that A's
  // body is B's too) may a contact of B's pose on that body be blamed on B; a different character
  // is the error, whatever its pose. B's file is let go once its pose is read: what it held is
  // reused by the solve and the write, where a fresh process pays for every page it touches.
  const StatusOr<VecX> qb = [&]() -> StatusOr<VecX> {
    StatusOr<io::Character> b = load_character_with_limits(options.inputs[1], options, io::kCapsulesOnly);
    if (!b.is_ok()) return b.status();
    return io::match_pose(a->character, *b);
  }();
  if (!qb.is_ok()) return qb.status();
  if (Status clear = require_clear_start(*a); !clear.is_ok()) return clear;
  if (Status clear = require_clear(*a, *qb, options.inputs[1]); !clear.is_ok()) return clear;

  solver::InterpolateOptions interpolate_options;
  if (options.max_steps > 0) interpolate_options.max_iterations = options.max_steps;
  StatusOr<std::vector<solver::Pin>> pins = pins_from_names(*a, options.pins, a->character.pose);
  if (!pins.is_ok()) return pins.status();
  interpolate_options.pins = *pins;
  interpolate_options.keep_going = within_time_limit(options, start);

  InterpolateRun run;
  run.load_seconds = seconds_since(start);
  run.result = solver::interpolate(a->character.skeleton, a->body, a->character.pose, *qb, interpolate_options);
  run.solve_seconds = seconds_since(start);
  run.pins = interpolate_options.pins;
  if (!run.result.success) return run;
  StatusOr<WrittenMotion> written = write_motion(*a, run.result.path, options, run.pins, "interpolate");
  if (!written.is_ok()) return written.status();
  run.written = *written;
  const solver::RepulsiveEnergy energy(a->character.skeleton, a->body);
  run.energy_first = energy.evaluate(a->character.pose).energy;
  run.energy_last = energy.evaluate(*qb).energy;
  return run;
}

int run_interpolate(const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  StatusOr<InterpolateRun> run = interpolate_and_write(options, start);
  if (!run.is_ok()) return report_error(run.status(), options.json);
  const solver::InterpolateResult& result = run->result;
  Summary s;
  s.set("command", std::string("interpolate"));
  s.set("steps", result.iterations);
  s.set("route", std::string(solver::route_name(result.route)));
  s.set("detail", result.detail);
  if (!result.success) {
    s.set("ok", false);
    s.set("seconds", run->solve_seconds);
    s.set("gap", result.gap);
    const std::string m = options.inputs[0] + " -> " + options.inputs[1] + ": no collision-free motion found: " +
                          (result.stopped ? time_limit_words(options) + " after " + std::to_string(result.iterations) +
                                                " iterations"
                                          : result.detail) +
                          "; nothing was written";
    s.set("error", m);
    std::fprintf(stderr, "untangle-cli: %s\n", m.c_str());
    return report(s, m, options.json, kExitSolverFailed);
  }
  const WrittenMotion& written = run->written;
  s.set("ok", true);
  s.set("seconds", seconds_since(start));
  s.set("solver_seconds", run->solve_seconds);
  s.set("energy_first", run->energy_first);
  s.set("energy_last", run->energy_last);
  describe_motion(s, written);
  std::ostringstream human;
  human << "interpolated " << options.inputs[0] << " -> " << options.inputs[1] << " (" << solver::route_name(result.route)
        << ", " << result.iterations << " iterations): " << written.frames << " frames, path "
        << written.metrics.length << " rad, sharpest corner " << written.metrics.sharpest_corner
        << " deg, min clearance " << written.min_clearance * 1000.0 << " mm; wrote " << options.output;
  return report(s, human.str(), options.json, kExitOk);
}

}  // namespace untangle::cli

#pragma once
// The work of `untangle-cli interpolate A.glb B.glb -o OUT.glb` without its report: load both
// poses, solve, smooth, check and write. The CLI reports what it returns; untangle-bench --peers
// times it, so that the benchmark measures exactly the command's pipeline.
#include <chrono>
#include <vector>

#include "cli/motion_output.h"
#include "cli/options.h"
#include "core/status.h"
#include "solver/interpolate.h"

namespace untangle::cli {

struct InterpolateRun {
  solver::InterpolateResult result;  // result.success false: nothing was written
  double solve_seconds = 0.0;        // from `start` until the solver returned (loading included)
  double load_seconds = 0.0;         // from `start` until both poses were loaded and checked
  std::vector<solver::Pin> pins;     // held by the solver and by the smoothing
  WrittenMotion written;             // when result.success
  double energy_first = 0.0, energy_last = 0.0;  // of pose A and pose B
};

// Bad input and a failed write are the error; a solver that finds no motion is not (see result).
StatusOr<InterpolateRun> interpolate_and_write(const Options& options, std::chrono::steady_clock::time_point start);

}  // namespace untangle::cli

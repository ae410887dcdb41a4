// untangle-bench: the speed and quality figures of the solver on ../shared/bench, as a table.
// Not a test: targets are printed beside the measurements, never asserted. See kUsage below.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/bench_util.h"
#include "bench/peers_bench.h"
#include "bench/rrt_peer.h"
#include "bench/scaling_bench.h"
#include "bench/startup_figures.h"
#include "core/process_memory.h"
#include "io/character.h"
#include "rig/body.h"
#include "rig/motion.h"
#include "solver/certify.h"
#include "solver/interpolate.h"
#include "solver/path_metrics.h"
#include "solver/smooth.h"
#include "solver/unfold.h"

using namespace untangle;
using namespace untangle::bench;

namespace {

const char* kUsage =
    "usage: untangle-bench [BENCH_DIR]\n"
    "       untangle-bench --peers [--seed N] [--time-limit S] [--cli PATH] [BENCH_DIR]\n"
    "\n"
    "Without --peers: energy + gradient cost, then unfold and interpolate on every benchmark case\n"
    "(solve and smooth times, clearance, path length, sharpest corner), with the targets beside.\n"
    "--peers: each benchmark pair by untangle-cli interpolate end to end (in process and as the built\n"
    "command) against OMPL's RRT-Connect + path simplifier on the same capsules, and the time ratios.\n"
    "  --seed N        RRT-Connect's and the simplifier's random seed (default 1)\n"
    "  --time-limit S  seconds RRT-Connect may plan a pair before it counts as failed (default 5)\n"
    "  --cli PATH      the untangle-cli to time (default: the one beside untangle-bench)\n"
    "BENCH_DIR defaults to ../shared/bench (run from the project root).\n";

struct Row {
  int steps = 0;
  double solve_ms = 0, smooth_ms = 0, clearance = 0, length = 0, corner = 0;
  bool verified = false;
};

// Smooths like the CLI (30 fps at 1.5 rad/s, steps judged at their samples: solver/output_motion.h)
// and checks the motion as glTF plays it. A motion failing this check is one the CLI would smooth
// again with every step certified: the table would show it as not verified.
Row finish(const rig::Skeleton& s, const rig::Body& body, const std::vector<VecX>& path, Row row) {
  const auto t = Clock::now();
  rig::Motion motion;
  solver::SmoothOptions sampled;
  sampled.certify_steps = false;
  motion.frames = solver::smooth_path(s, body, path, 1.5 / 30.0, sampled);
  row.smooth_ms = ms_since(t);
  const solver::MotionCheck check = solver::check_keyed_motion(s, body, rig::keyed_from_motion(s, motion));
  const solver::PathMetrics m = solver::measure_path(s, motion.frames);
  row.verified = check.intersection_free;
  row.clearance = check.min_clearance;
  row.length = m.length;
  row.corner = m.sharpest_corner;
  return row;
}

// Issue 9's targets for the 177-pair benchmark rig: one energy + gradient on one core, and smoothing
// that costs no more than the solve it smooths.
constexpr double kEvaluationTargetUs = 3.0;
constexpr double kSmoothOverSolveTarget = 1.0;

const char* met(bool yes) { return yes ? "met" : "NOT met"; }

void print_row(const char* label, const Row& r, const char* route) {
  std::printf("%-10s %6d %9.2f %9.2f %10.2f %9.2f %9.1f  %-8s %s\n", label, r.steps, r.solve_ms, r.smooth_ms,
              r.clearance * 1000.0, r.length, r.corner, r.verified ? "yes" : "NO", route);
}

int run_solver_table(const std::string& dir) {
  const io::Character rig_file = load_or_die(dir + "/rig.glb");
  const rig::Skeleton& skeleton = rig_file.skeleton;
  const rig::Body body = rig::build_body(skeleton);

  // Energy + gradient, on a tangled pose.
  {
    const VecX q = *io::match_pose(rig_file, load_or_die(pose_file(dir, "unfold", 0)));
    const solver::RepulsiveEnergy energy(skeleton, body);
    VecX g;
    const int n = 20000;
    const auto t = Clock::now();
    for (int i = 0; i < n; ++i) energy.evaluate_with_gradient(q, g);
    const double us = ms_since(t) * 1000.0 / n;
    std::printf("energy + gradient: %.2f us per evaluation (%zu pairs; target <= %.0f us: %s)\n\n", us,
                body.pairs.size(), kEvaluationTargetUs, met(us <= kEvaluationTargetUs));
  }

  std::printf("%-10s %6s %9s %9s %10s %9s %9s  %-8s %s\n", "case", "steps", "solve ms", "smooth ms", "min clr mm",
              "path rad", "corner °", "verified", "route");
  std::vector<double> unfold_ms, pair_ms, pair_length, pair_corner;
  std::vector<double> smooth_over_solve;  // of every case that was smoothed
  for (int i = 0; i < 12; ++i) {
    const VecX q = *io::match_pose(rig_file, load_or_die(pose_file(dir, "unfold", i)));
    const auto t = Clock::now();
    const solver::UnfoldResult r = solver::unfold(skeleton, body, q);
    Row row;
    row.solve_ms = ms_since(t);
    row.steps = static_cast<int>(r.path.size()) - 1;
    unfold_ms.push_back(row.solve_ms);
    char label[32];
    std::snprintf(label, sizeof label, "unfold %02d", i);
    row = finish(skeleton, body, r.path, row);
    if (row.smooth_ms > 0.0) smooth_over_solve.push_back(row.smooth_ms / row.solve_ms);
    print_row(label, row, solver::stop_reason_name(r.reason));
  }
  for (int i = 0; i < 6; ++i) {
    const VecX a = *io::match_pose(rig_file, load_or_die(pose_file(dir, "pairs", 2 * i)));
    const VecX b = *io::match_pose(rig_file, load_or_die(pose_file(dir, "pairs", 2 * i + 1)));
    const auto t = Clock::now();
    const solver::InterpolateResult r = solver::interpolate(skeleton, body, a, b);
    Row row;
    row.solve_ms = ms_since(t);
    row.steps = r.iterations;
    pair_ms.push_back(row.solve_ms);
    char label[32];
    std::snprintf(label, sizeof label, "pair %02d", i);
    if (!r.success) {
      print_row(label, row, "failed");
      continue;
    }
    row = finish(skeleton, body, r.path, row);
    if (row.smooth_ms > 0.0) smooth_over_solve.push_back(row.smooth_ms / row.solve_ms);
    pair_length.push_back(row.length);
    pair_corner.push_back(row.corner);
    print_row(label, row, solver::route_name(r.route));
  }
  // Robustness beyond the six given pairs: every pair of the 24 benchmark poses.
  {
    std::vector<VecX> all;
    for (const char* folder : {"unfold", "pairs"})
      for (int i = 0; i < 12; ++i) all.push_back(*io::match_pose(rig_file, load_or_die(pose_file(dir, folder, i))));
    int direct = 0, through_unfolded = 0, failed = 0, uncertified = 0;
    const solver::MotionChecker checker(skeleton, body);
    for (size_t i = 0; i < all.size(); ++i)
      for (size_t j = i + 1; j < all.size(); ++j) {
        const solver::InterpolateResult r = solver::interpolate(skeleton, body, all[i], all[j]);
        if (!r.success) {
          ++failed;
          continue;
        }
        (r.route == solver::Route::kDirect ? direct : through_unfolded) += 1;
        if (!checker.check_path(r.path).intersection_free) ++uncertified;
      }
    std::printf("\nall %zu pairs of the 24 bench poses: %d direct, %d through the unfolded poses, %d failed, "
                "%d paths failing their check\n", all.size() * (all.size() - 1) / 2, direct, through_unfolded,
                failed, uncertified);
  }
  std::printf("\nunfold median %.2f ms (target <= 20 ms)\n", median(unfold_ms));
  std::printf("pairs: %zu/6 interpolated, median %.2f ms (target <= 10 ms)\n", pair_length.size(), median(pair_ms));
  if (!pair_length.empty())
    std::printf("pairs: path %.2f-%.2f rad (RRT-Connect + simplifier: 8.3-13.8), sharpest corner %.1f° (target <= 20°)\n",
                *std::min_element(pair_length.begin(), pair_length.end()),
                *std::max_element(pair_length.begin(), pair_length.end()),
                *std::max_element(pair_corner.begin(), pair_corner.end()));
  if (!smooth_over_solve.empty()) {
    const double worst = *std::max_element(smooth_over_solve.begin(), smooth_over_solve.end());
    std::printf("smoothing / solve: median %.2f, worst %.2f over %zu cases (target <= %.1f: %s)\n",
                median(smooth_over_solve), worst, smooth_over_solve.size(), kSmoothOverSolveTarget,
                met(worst <= kSmoothOverSolveTarget));
  }
  // Larger rigs, built from this one (scaling_bench.h).
  bench::ScalingInput scaling{&skeleton, {}, {}};
  for (int i = 0; i < 12; ++i) scaling.unfold_poses.push_back(*io::match_pose(rig_file, load_or_die(pose_file(dir, "unfold", i))));
  for (int i = 0; i < 6; ++i)
    scaling.pairs.emplace_back(*io::match_pose(rig_file, load_or_die(pose_file(dir, "pairs", 2 * i))),
                               *io::match_pose(rig_file, load_or_die(pose_file(dir, "pairs", 2 * i + 1))));
  std::printf("\n");
  bench::print_scaling_table(scaling);
  bench::print_startup_figures();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // As untangle-cli and the editor do: the in-process runs time their pipeline under the same
  // allocator policy (and RRT-Connect, in this process too, runs under it alike).
  untangle::keep_freed_memory();
  bool peers = false;
  PeersOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--help" || word == "-h") {
      std::printf("%s", kUsage);
      return 0;
    } else if (word == "--peers") {
      peers = true;
    } else if (word == "--seed") {
      options.seed = static_cast<unsigned>(number_of("untangle-bench", kUsage, argc, argv, i, kMinSeed, kMaxSeed));
    } else if (word == "--time-limit") {
      options.time_limit = number_of("untangle-bench", kUsage, argc, argv, i, kMinPlanSeconds, kMaxPlanSeconds);
    } else if (word == "--cli") {
      options.cli = value_of("untangle-bench", kUsage, argc, argv, i);
    } else if (word.rfind("-", 0) == 0) {
      std::fprintf(stderr, "untangle-bench: unknown option '%s'\n%s", word.c_str(), kUsage);
      return 2;
    } else {
      options.bench_dir = word;
    }
  }
  return peers ? run_peers(options) : run_solver_table(options.bench_dir);
}

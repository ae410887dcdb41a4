#include "bench/peers_bench.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <utility>

#include "bench/bench_util.h"
#include "bench/rrt_peer.h"
#include "bench/run_command.h"
#include "cli/interpolate_run.h"
#include "rig/body.h"
#include "solver/certify.h"
#include "solver/energy.h"
#include "solver/path_metrics.h"

namespace untangle::bench {

namespace {

constexpr int kPairs = 6;  // ../shared/bench/pairs: (000 -> 001) ... (010 -> 011)
constexpr int kRuns = 3;   // each time is the median of this many runs
// Issue 9's targets for ours / RRT-Connect + simplify, end to end.
constexpr double kTargetMedianRatio = 0.5;
constexpr double kTargetWorstRatio = 1.0;

struct OursRow {
  bool ok = false;
  double in_process_ms = 0.0, command_ms = 0.0;
  double length = 0.0, corner = 0.0, clearance = 0.0;
  // Of the median in-process run: load (both poses, checked), solve, smooth, check, write; ms.
  double stage_ms[5] = {0, 0, 0, 0, 0};
  std::string failure;
};

struct PeerRow {
  bool ok = false;
  double ms = 0.0, plan_ms = 0.0, simplify_ms = 0.0;
  double length = 0.0, corner = 0.0, clearance = 0.0;  // clearance: smallest over the path's states
  std::string status;
  bool repeatable = true;  // every run gave the same path
  solver::MotionCheck check;  // the certified check between the states
};

// The CLI's own words for the command, parsed as untangle-cli parses them.
cli::Options interpolate_words(const std::string& a, const std::string& b, const std::string& out) {
  std::vector<std::string> words = {"untangle-cli", "interpolate", a, b, "-o", out};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  std::string error;
  const std::optional<cli::Options> options = cli::parse_options(static_cast<int>(argv.size()), argv.data(), error);
  if (!options) {
    std::fprintf(stderr, "untangle-bench: %s\n", error.c_str());
    std::exit(2);
  }
  return *options;
}

OursRow time_ours(const std::string& cli_path, const std::string& a, const std::string& b, const std::string& out) {
  OursRow row;
  const cli::Options options = interpolate_words(a, b, out);
  std::vector<double> in_process, command;
  std::vector<std::array<double, 5>> stages;
  for (int run = 0; run < kRuns; ++run) {
    const auto start = Clock::now();
    const StatusOr<cli::InterpolateRun> r = cli::interpolate_and_write(options, start);
    in_process.push_back(ms_since(start));
    if (!r.is_ok() || !r->result.success) {
      row.failure = r.is_ok() ? r->result.detail : r.status().message();
      return row;
    }
    row.length = r->written.metrics.length;
    row.corner = r->written.metrics.sharpest_corner;
    row.clearance = r->written.min_clearance;
    const cli::WrittenMotion& w = r->written;
    stages.push_back({1e3 * r->load_seconds, 1e3 * (r->solve_seconds - r->load_seconds), 1e3 * w.smooth_seconds,
                      1e3 * w.check_seconds, 1e3 * w.write_seconds});
  }
  const size_t median_run = static_cast<size_t>(
      std::find(in_process.begin(), in_process.end(), median(in_process)) - in_process.begin());
  for (int s = 0; s < 5; ++s) row.stage_ms[s] = stages[std::min(median_run, stages.size() - 1)][s];
  for (int run = 0; run < kRuns; ++run) {
    const CommandRun c = run_command({cli_path, "interpolate", a, b, "-o", out});
    if (!c.started || c.exit_code != 0) {
      row.failure = c.started ? "untangle-cli exited with " + std::to_string(c.exit_code) : c.error;
      return row;
    }
    command.push_back(c.wall_ms);
  }
  row.ok = true;
  row.in_process_ms = median(in_process);
  row.command_ms = median(command);
  return row;
}

// Load both poses + plan + simplify, in process; the peer writes nothing.
PeerRow time_peer(const std::string& a_file, const std::string& b_file, const PeersOptions& options) {
  PeerRow row;
  RrtPeerOptions rrt;
  rrt.seed = options.seed;
  rrt.time_limit = options.time_limit;
  std::vector<double> total, plan, simplify;
  std::vector<VecX> first_path;
  for (int run = 0; run < kRuns; ++run) {
    const auto start = Clock::now();
    const io::Character a = load_or_die(a_file);
    const io::Character b = load_or_die(b_file);
    const StatusOr<VecX> qb = io::match_pose(a, b);
    if (!qb.is_ok()) {
      row.status = qb.status().message();
      return row;
    }
    const rig::Body body = rig::build_body(a.skeleton);
    const RrtPeerResult r = plan_rrt_connect(a.skeleton, body, a.pose, *qb, rrt);
    total.push_back(ms_since(start));
    row.status = r.status;
    if (!r.solved) return row;
    plan.push_back(r.plan_ms);
    simplify.push_back(r.simplify_ms);
    if (run == 0) first_path = r.path;
    row.repeatable = row.repeatable && r.path == first_path;
    // Measured outside the timing: what the path is, and whether it is clear between its states.
    if (run == kRuns - 1) {
      const solver::PathMetrics m = solver::measure_path(a.skeleton, r.path);
      row.length = m.length;
      row.corner = m.sharpest_corner;
      const solver::RepulsiveEnergy energy(a.skeleton, body);
      row.clearance = energy.evaluate(r.path.front()).min_clearance;
      for (const VecX& q : r.path) row.clearance = std::min(row.clearance, energy.evaluate(q).min_clearance);
      row.check = solver::MotionChecker(a.skeleton, body).check_path(r.path);
    }
  }
  row.ok = true;
  row.ms = median(total);
  row.plan_ms = median(plan);
  row.simplify_ms = median(simplify);
  return row;
}

std::string verdict(const solver::MotionCheck& check) {
  if (!check.decided()) return "undecided";
  if (check.intersection_free) return "yes";
  char text[64];
  std::snprintf(text, sizeof text, "NO (t=%.2f)", check.first_contact_time);
  return text;
}

void print_summary(const char* what, const std::vector<double>& ratios, int pairs) {
  if (ratios.empty()) {
    std::printf("%s: no pair solved by both\n", what);
    return;
  }
  const double med = median(ratios), worst = *std::max_element(ratios.begin(), ratios.end());
  std::printf("%s over %zu/%d pairs: median %.2f (target <= %.1f: %s), worst %.2f (target <= %.1f: %s)\n", what,
              ratios.size(), pairs, med, kTargetMedianRatio, med <= kTargetMedianRatio ? "met" : "NOT met", worst,
              kTargetWorstRatio, worst <= kTargetWorstRatio ? "met" : "NOT met");
}

void print_legend(const PeersOptions& options) {
  std::printf("Ours: untangle-cli interpolate A.glb B.glb -o OUT.glb (load both, solve, smooth, check, write the .glb\n"
              "to a temp folder), in process (the CLI's own pipeline) and as the built command (start-up included).\n"
              "RRT: load both + OMPL RRT-Connect (default range, validity resolution 0.002, seed %u, %.0f s limit)\n"
              "+ PathSimplifier::simplifyMax, in process, writes nothing (plan, simp: its two parts).\n"
              "Times: median of %d runs, ms. Clearances in mm.\n"
              "Lengths (rad) and sharpest corners (deg) by solver::measure_path; ours on the written frames.\n"
              "Clearance: ours certified along the motion; RRT smallest at its states. 'cert' = our MotionChecker\n"
              "over the RRT path between its states.\n\n",
              options.seed, options.time_limit, kRuns);
  std::printf("%-7s %8s %8s %8s %6s %6s | %6s %6s | %6s %6s | %6s %6s | %6s %6s | %s\n", "pair", "ours", "cli",
              "RRT", "o/RRT", "c/RRT", "len o", "len R", "cor o", "cor R", "clr o", "clr R", "plan", "simp", "RRT cert");
}

// Every file before the first row: a missing one would otherwise end the run halfway through the table.
bool bench_files_exist(const std::string& dir) {
  for (int i = 0; i < 2 * kPairs; ++i) {
    const std::string file = pose_file(dir, "pairs", i);
    if (!std::filesystem::is_regular_file(file)) {
      std::fprintf(stderr, "untangle-bench: %s: no such file (BENCH_DIR names the benchmark folder)\n", file.c_str());
      return false;
    }
  }
  return true;
}

}  // namespace

int run_peers(const PeersOptions& options) {
  const std::string cli_path = options.cli.empty() ? own_folder() + "/untangle-cli" : options.cli;
  if (!std::filesystem::exists(cli_path)) {
    std::fprintf(stderr, "untangle-bench: %s: no untangle-cli there to time (--cli PATH names another)\n",
                 cli_path.c_str());
    return 2;
  }
  if (!bench_files_exist(options.bench_dir)) return 2;
  char pattern[] = "/tmp/untangle-bench-peers-XXXXXX";
  if (!mkdtemp(pattern)) {
    std::fprintf(stderr, "untangle-bench: cannot make a temporary folder under /tmp\n");
    return 2;
  }
  const std::filesystem::path temp = pattern;

  print_legend(options);
  std::vector<double> ratio, command_ratio;
  std::vector<std::pair<std::string, OursRow>> stage_rows;
  for (int i = 0; i < kPairs; ++i) {
    const std::string a = pose_file(options.bench_dir, "pairs", 2 * i);
    const std::string b = pose_file(options.bench_dir, "pairs", 2 * i + 1);
    const std::string out = (temp / ("pair_" + std::to_string(i) + ".glb")).string();
    const OursRow ours = time_ours(cli_path, a, b, out);
    const PeerRow peer = time_peer(a, b, options);
    char label[16];
    std::snprintf(label, sizeof label, "pair %02d", i);
    if (!ours.ok) std::printf("%-7s ours failed: %s\n", label, ours.failure.c_str());
    if (!peer.ok) std::printf("%-7s RRT-Connect failed: %s\n", label, peer.status.c_str());
    if (ours.ok) stage_rows.emplace_back(label, ours);
    if (!ours.ok || !peer.ok) continue;
    ratio.push_back(ours.in_process_ms / peer.ms);
    command_ratio.push_back(ours.command_ms / peer.ms);
    std::printf("%-7s %8.1f %8.1f %8.1f %6.2f %6.2f | %6.2f %6.2f | %6.1f %6.1f | %6.1f %6.1f | %6.1f %6.1f | %s%s\n",
                label, ours.in_process_ms, ours.command_ms, peer.ms, ratio.back(), command_ratio.back(), ours.length,
                peer.length, ours.corner, peer.corner, ours.clearance * 1000.0, peer.clearance * 1000.0, peer.plan_ms,
                peer.simplify_ms, verdict(peer.check).c_str(), peer.repeatable ? "" : " (paths differed between runs)");
  }
  std::printf("\n");
  print_summary("ours/RRT (in process)", ratio, kPairs);
  print_summary("cli/RRT  (as a command)", command_ratio, kPairs);
  // Where our in-process time goes, so that the next change aims at the largest part.
  std::printf("\nours in process by stage (ms, the median run): load both poses, solve, smooth, check, write\n");
  std::printf("%-7s %6s %6s %6s %6s %6s\n", "pair", "load", "solve", "smooth", "check", "write");
  for (const auto& [label, row] : stage_rows)
    std::printf("%-7s %6.1f %6.1f %6.1f %6.1f %6.1f\n", label.c_str(), row.stage_ms[0], row.stage_ms[1],
                row.stage_ms[2], row.stage_ms[3], row.stage_ms[4]);
  std::error_code ec;
  std::filesystem::remove_all(temp, ec);
  return 0;
}

}  // namespace untangle::bench

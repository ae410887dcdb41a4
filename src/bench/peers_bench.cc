#include "bench/peers_bench.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <utility>

#include "bench/bench_util.h"
#include "bench/rrt_peer.h"
#include "bench/rrt_problem.h"
#include "bench/run_command.h"
#include "cli/interpolate_run.h"
#include "rig/body.h"
#include "solver/certify.h"
#include "solver/energy.h"
#include "solver/path_metrics.h"

namespace untangle::bench {

namespace {

constexpr int kPairs = 6;  // ../shared/bench/pairs: (000 -> 001) ... (010 -> 011)
constexpr int kRuns = 7;   // each time is the median of this many runs, taken in turn with the peer's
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
  double ms = 0.0, command_ms = 0.0, plan_ms = 0.0, simplify_ms = 0.0;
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

// Our side of a pair, one run at a time, so that its runs can be interleaved with the peer's: on a
// shared machine whose speed drifts over seconds, runs taken in turn see the same machine.
class OursTiming {
 public:
  OursTiming(std::string cli_path, std::string a, std::string b, std::string out)
      : cli_path_(std::move(cli_path)), a_(std::move(a)), b_(std::move(b)), out_(std::move(out)),
        options_(interpolate_words(a_, b_, out_)) {}

  // The CLI's pipeline in this process; false (and failure said) when it did not write a motion.
  bool run_in_process() {
    const auto start = Clock::now();
    const StatusOr<cli::InterpolateRun> r = cli::interpolate_and_write(options_, start);
    in_process_.push_back(ms_since(start));
    if (!r.is_ok() || !r->result.success) {
      row_.failure = r.is_ok() ? r->result.detail : r.status().message();
      return false;
    }
    row_.length = r->written.metrics.length;
    row_.corner = r->written.metrics.sharpest_corner;
    row_.clearance = r->written.min_clearance;
    const cli::WrittenMotion& w = r->written;
    stages_.push_back({1e3 * r->load_seconds, 1e3 * (r->solve_seconds - r->load_seconds), 1e3 * w.smooth_seconds,
                       1e3 * w.check_seconds, 1e3 * w.write_seconds});
    return true;
  }

  // The built command, start-up included.
  bool run_as_command() {
    const CommandRun c = run_command({cli_path_, "interpolate", a_, b_, "-o", out_});
    if (!c.started || c.exit_code != 0) {
      row_.failure = c.started ? "untangle-cli exited with " + std::to_string(c.exit_code) : c.error;
      return false;
    }
    command_.push_back(c.wall_ms);
    return true;
  }

  // Medians over the runs; the stages are those of the median in-process run.
  OursRow finish() {
    if (!row_.failure.empty() || in_process_.empty() || command_.empty()) return row_;
    const size_t median_run = static_cast<size_t>(
        std::find(in_process_.begin(), in_process_.end(), median(in_process_)) - in_process_.begin());
    for (int s = 0; s < 5; ++s) row_.stage_ms[s] = stages_[std::min(median_run, stages_.size() - 1)][s];
    row_.ok = true;
    row_.in_process_ms = median(in_process_);
    row_.command_ms = median(command_);
    return row_;
  }

 private:
  std::string cli_path_, a_, b_, out_;
  cli::Options options_;
  OursRow row_;
  std::vector<double> in_process_, command_;
  std::vector<std::array<double, 5>> stages_;
};

// The peer's side: load both poses + plan + simplify, in process and as untangle-bench-rrt (start-up
// included); the peer writes nothing.
class PeerTiming {
 public:
  PeerTiming(std::string rrt_path, std::string a, std::string b, const PeersOptions& options)
      : rrt_path_(std::move(rrt_path)), a_(std::move(a)), b_(std::move(b)) {
    rrt_.seed = options.seed;
    rrt_.time_limit = options.time_limit;
  }

  // One run; `last` also measures the path (outside the timing). False when it found no path.
  bool run(bool last) {
    const auto start = Clock::now();
    const StatusOr<PeerProblem> problem = load_peer_problem(a_, b_);
    if (!problem.is_ok()) {
      row_.status = problem.status().message();
      failed_ = true;
      return false;
    }
    const io::Character& a = problem->a;
    const rig::Body& body = problem->body;
    const RrtPeerResult r = plan_rrt_connect(a.skeleton, body, a.pose, problem->qb, rrt_);
    total_.push_back(ms_since(start));
    row_.status = r.status;
    if (!r.solved) {
      failed_ = true;
      return false;
    }
    plan_.push_back(r.plan_ms);
    simplify_.push_back(r.simplify_ms);
    if (first_path_.empty()) first_path_ = r.path;
    row_.repeatable = row_.repeatable && r.path == first_path_;
    if (last) {
      const solver::PathMetrics m = solver::measure_path(a.skeleton, r.path);
      row_.length = m.length;
      row_.corner = m.sharpest_corner;
      const solver::RepulsiveEnergy energy(a.skeleton, body);
      row_.clearance = energy.evaluate(r.path.front()).min_clearance;
      for (const VecX& q : r.path) row_.clearance = std::min(row_.clearance, energy.evaluate(q).min_clearance);
      row_.check = solver::MotionChecker(a.skeleton, body).check_path(r.path);
    }
    return true;
  }

  // The same as the built command, start-up included.
  bool run_as_command() {
    const CommandRun c = run_command(
        {rrt_path_, a_, b_, "--seed", std::to_string(rrt_.seed), "--time-limit", std::to_string(rrt_.time_limit)});
    if (!c.started || c.exit_code != 0) {
      row_.status = c.started ? "untangle-bench-rrt exited with " + std::to_string(c.exit_code) : c.error;
      failed_ = true;
      return false;
    }
    command_.push_back(c.wall_ms);
    return true;
  }

  PeerRow finish() {
    if (failed_ || total_.empty() || command_.empty()) return row_;
    row_.ok = true;
    row_.ms = median(total_);
    row_.command_ms = median(command_);
    row_.plan_ms = median(plan_);
    row_.simplify_ms = median(simplify_);
    return row_;
  }

 private:
  std::string rrt_path_, a_, b_;
  RrtPeerOptions rrt_;
  PeerRow row_;
  bool failed_ = false;
  std::vector<double> total_, command_, plan_, simplify_;
  std::vector<VecX> first_path_;
};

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
  std::printf(
      "Ours: untangle-cli interpolate A.glb B.glb -o OUT.glb (load both, solve, smooth, check, write the .glb\n"
      "to a temp folder), in process (the CLI's own pipeline) and as the built command (start-up included).\n"
      "RRT: load both + OMPL RRT-Connect (default range, validity resolution 0.002, seed %u, %.0f s limit)\n"
      "+ PathSimplifier::simplifyMax, writes nothing (plan, simp: its two parts), in process and as a command\n"
      "(untangle-bench-rrt, start-up included: RRTc).\n"
      "Times: median of %d runs, ms, ours and RRT's taken in turn. Clearances in mm.\n"
      "Lengths (rad) and sharpest corners (deg) by solver::measure_path; ours on the written frames.\n"
      "Clearance: ours certified along the motion; RRT smallest at its states. 'cert' = our MotionChecker\n"
      "over the RRT path between its states.\n\n",
      options.seed, options.time_limit, kRuns);
  std::printf("%-7s %8s %8s %8s %8s %6s %6s %6s | %6s %6s | %6s %6s | %6s %6s | %6s %6s | %s\n", "pair", "ours", "cli",
              "RRT", "RRTc", "o/RRT", "c/RRT", "c/RRTc", "len o", "len R", "cor o", "cor R", "clr o", "clr R", "plan",
              "simp", "RRT cert");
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
  const std::string rrt_path = own_folder() + "/untangle-bench-rrt";
  if (!std::filesystem::exists(rrt_path)) {
    std::fprintf(stderr,
                 "untangle-bench: %s: no untangle-bench-rrt there to time (it is built beside untangle-bench)\n",
                 rrt_path.c_str());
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
  std::vector<double> ratio, command_ratio, commands_ratio;
  std::vector<std::pair<std::string, OursRow>> stage_rows;
  for (int i = 0; i < kPairs; ++i) {
    const std::string a = pose_file(options.bench_dir, "pairs", 2 * i);
    const std::string b = pose_file(options.bench_dir, "pairs", 2 * i + 1);
    const std::string out = (temp / ("pair_" + std::to_string(i) + ".glb")).string();
    // Runs in turn: ours in process, the peer, ours as a command, the peer as a command.
    OursTiming ours_timing(cli_path, a, b, out);
    PeerTiming peer_timing(rrt_path, a, b, options);
    bool ours_going = true, peer_going = true;
    for (int run = 0; run < kRuns && (ours_going || peer_going); ++run) {
      ours_going = ours_going && ours_timing.run_in_process();
      peer_going = peer_going && peer_timing.run(run == kRuns - 1);
      ours_going = ours_going && ours_timing.run_as_command();
      peer_going = peer_going && peer_timing.run_as_command();
    }
    const OursRow ours = ours_timing.finish();
    const PeerRow peer = peer_timing.finish();
    char label[16];
    std::snprintf(label, sizeof label, "pair %02d", i);
    if (!ours.ok) std::printf("%-7s ours failed: %s\n", label, ours.failure.c_str());
    if (!peer.ok) std::printf("%-7s RRT-Connect failed: %s\n", label, peer.status.c_str());
    if (ours.ok) stage_rows.emplace_back(label, ours);
    if (!ours.ok || !peer.ok) continue;
    ratio.push_back(ours.in_process_ms / peer.ms);
    command_ratio.push_back(ours.command_ms / peer.ms);
    commands_ratio.push_back(ours.command_ms / peer.command_ms);
    std::printf(
        "%-7s %8.1f %8.1f %8.1f %8.1f %6.2f %6.2f %6.2f | %6.2f %6.2f | %6.1f %6.1f | %6.1f %6.1f | %6.1f %6.1f | "
        "%s%s\n",
        label, ours.in_process_ms, ours.command_ms, peer.ms, peer.command_ms, ratio.back(), command_ratio.back(),
        commands_ratio.back(), ours.length, peer.length, ours.corner, peer.corner, ours.clearance * 1000.0,
        peer.clearance * 1000.0, peer.plan_ms, peer.simplify_ms, verdict(peer.check).c_str(),
        peer.repeatable ? "" : " (paths differed between runs)");
  }
  std::printf("\n");
  print_summary("ours/RRT (in process)", ratio, kPairs);
  print_summary("cli/RRT  (ours as a command, RRT in process)", command_ratio, kPairs);
  print_summary("cli/RRTc (both as commands)", commands_ratio, kPairs);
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

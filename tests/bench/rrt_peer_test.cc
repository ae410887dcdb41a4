#include "bench/rrt_peer.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "bench/rrt_problem.h"
#include "solver/energy.h"

namespace untangle::bench {
namespace {

// The first benchmark pair, on the first pose's capsules, as untangle-bench --peers plans it.
PeerProblem load_pair() {
  StatusOr<PeerProblem> pair =
      load_peer_problem(UNTANGLE_BENCH_DIR "/pairs/pose_000.glb", UNTANGLE_BENCH_DIR "/pairs/pose_001.glb");
  EXPECT_TRUE(pair.is_ok()) << pair.status().message();
  return std::move(pair.value());
}

// Generous for a planner that solves this pair in well under a second, so that a loaded machine
// does not turn a found path into a timeout; the test never judges the time taken.
RrtPeerOptions short_budget() {
  RrtPeerOptions options;
  options.time_limit = 10.0;
  return options;
}

TEST(RrtPeer, PlansAPathFromAToBWhoseStatesAreAllClearAndWithinTheLimits) {
  const PeerProblem pair = load_pair();
  const rig::Skeleton& s = pair.a.skeleton;
  const RrtPeerResult r = plan_rrt_connect(s, pair.body, pair.a.pose, pair.qb, short_budget());
  ASSERT_TRUE(r.solved) << r.status;
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_GE(r.planned_states, 2);
  EXPECT_TRUE(r.path.front().isApprox(pair.a.pose, 1e-12));
  EXPECT_TRUE(r.path.back().isApprox(pair.qb, 1e-12));
  const solver::RepulsiveEnergy energy(s, pair.body);
  for (size_t i = 0; i < r.path.size(); ++i) {
    ASSERT_EQ(r.path[i].size(), s.coordinate_count());
    EXPECT_GT(energy.evaluate(r.path[i]).min_clearance, 0.0) << "state " << i << " of " << r.path.size();
    for (int k = 0; k < s.coordinate_count(); ++k) {
      if (!s.is_free(k)) continue;
      // The box is the limits, widened only as far as the two poses themselves lie outside them.
      const double lo = std::min({s.lower(k), pair.a.pose[k], pair.qb[k]});
      const double hi = std::max({s.upper(k), pair.a.pose[k], pair.qb[k]});
      EXPECT_GE(r.path[i][k], lo) << "state " << i << ", coordinate " << k;
      EXPECT_LE(r.path[i][k], hi) << "state " << i << ", coordinate " << k;
    }
  }
}

TEST(RrtPeer, TheSameSeedPlansTheSamePathAndSimplifyingShortensIt) {
  const PeerProblem pair = load_pair();
  RrtPeerOptions options = short_budget();
  const RrtPeerResult first = plan_rrt_connect(pair.a.skeleton, pair.body, pair.a.pose, pair.qb, options);
  const RrtPeerResult again = plan_rrt_connect(pair.a.skeleton, pair.body, pair.a.pose, pair.qb, options);
  options.simplify = false;
  const RrtPeerResult raw = plan_rrt_connect(pair.a.skeleton, pair.body, pair.a.pose, pair.qb, options);
  ASSERT_TRUE(first.solved && again.solved && raw.solved);
  EXPECT_EQ(first.path, again.path);
  // Unsimplified, the path is the planner's own; the simplifier's shortcuts only ever shorten it.
  EXPECT_EQ(static_cast<int>(raw.path.size()), raw.planned_states);
  auto length = [](const std::vector<VecX>& path) {
    double sum = 0.0;
    for (size_t i = 1; i < path.size(); ++i) sum += (path[i] - path[i - 1]).norm();
    return sum;
  };
  EXPECT_LT(length(first.path), length(raw.path));
}

TEST(RrtPeer, NoTimeToPlanIsAFailureWithOmplsReasonAndNoPath) {
  const PeerProblem pair = load_pair();
  RrtPeerOptions options;
  options.time_limit = 0.0;
  const RrtPeerResult r = plan_rrt_connect(pair.a.skeleton, pair.body, pair.a.pose, pair.qb, options);
  EXPECT_FALSE(r.solved);
  EXPECT_FALSE(r.status.empty());
  EXPECT_TRUE(r.path.empty());
}

// untangle-bench-rrt as --peers runs it: its exit code and everything it printed.
struct Command {
  int exit_code = -1;
  std::string output;
};

Command run_rrt_command(const std::string& arguments) {
  Command c;
  FILE* pipe = popen((std::string(UNTANGLE_BENCH_RRT) + " " + arguments + " 2>&1").c_str(), "r");
  if (!pipe) return c;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe)) c.output += buffer;
  const int status = pclose(pipe);
  c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

TEST(RrtPeerCommand, PlansTheBenchPairAsTheInProcessPeerDoes) {
  const std::string a = UNTANGLE_BENCH_DIR "/pairs/pose_000.glb", b = UNTANGLE_BENCH_DIR "/pairs/pose_001.glb";
  const Command c = run_rrt_command(a + " " + b + " --seed 1 --time-limit 10");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  // The same seed plans the same path in process: the command says how many states it has.
  const PeerProblem pair = load_pair();
  const RrtPeerResult r = plan_rrt_connect(pair.a.skeleton, pair.body, pair.a.pose, pair.qb, short_budget());
  ASSERT_TRUE(r.solved);
  EXPECT_NE(c.output.find(": " + std::to_string(r.path.size()) + " states (planned " +
                          std::to_string(r.planned_states) + ")"),
            std::string::npos)
      << c.output;
}

TEST(RrtPeerCommand, HelpIsExit0AndSaysTheWords) {
  // The start-up table times `--help` (startup_figures.cc), and a failing one leaves its row empty.
  const Command c = run_rrt_command("--help");
  EXPECT_EQ(c.exit_code, 0) << c.output;
  EXPECT_EQ(c.output.rfind("usage: untangle-bench-rrt A.glb B.glb", 0), 0u) << c.output;
}

TEST(RrtPeerCommand, BadWordsAndFilesAreExit2NamingThem) {
  const std::string a = UNTANGLE_BENCH_DIR "/pairs/pose_000.glb";
  const std::pair<std::string, std::string> cases[] = {
      {a + " /no/such/pose.glb", "/no/such/pose.glb"},
      {a, "usage: untangle-bench-rrt"},
      {a + " " + a + " --seed x", "--seed takes a number in [1, 4294967295], not 'x'"},
      {a + " " + a + " --time-limit 0", "--time-limit takes a number in [0.001, 3600], not '0'"},
      {a + " " + a + " --fast", "--fast: not understood"}};
  for (const auto& [arguments, words] : cases) {
    const Command c = run_rrt_command(arguments);
    EXPECT_EQ(c.exit_code, 2) << arguments << ": " << c.output;
    EXPECT_NE(c.output.find(words), std::string::npos) << arguments << ": " << c.output;
  }
}

}  // namespace
}  // namespace untangle::bench

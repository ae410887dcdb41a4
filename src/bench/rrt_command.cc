// untangle-bench-rrt A.glb B.glb [--seed N] [--time-limit S]: the peer planner as a command, so
// that untangle-bench --peers can time it start-up included, as it times untangle-cli. It loads
// both poses, plans with RRT-Connect and simplifies (rrt_peer.h), as the in-process peer does,
// and writes nothing. Exit 0: solved (or --help); 1: no path within the time limit; 2: bad words
// or files. Its --help is also the start-up table's Eigen + OMPL program (startup_figures.h).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/bench_util.h"
#include "bench/rrt_peer.h"
#include "bench/rrt_problem.h"
#include "core/process_memory.h"

namespace {

constexpr const char* kProgram = "untangle-bench-rrt";
constexpr const char* kUsage = "usage: untangle-bench-rrt A.glb B.glb [--seed N] [--time-limit S] | --help\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace untangle::bench;
  RrtPeerOptions options;
  std::string files[2];
  int given = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--help") {
      std::printf("%s", kUsage);
      return 0;
    }
    if (word == "--seed") {
      options.seed = static_cast<unsigned>(number_of(kProgram, kUsage, argc, argv, i, kMinSeed, kMaxSeed));
    } else if (word == "--time-limit") {
      options.time_limit = number_of(kProgram, kUsage, argc, argv, i, kMinPlanSeconds, kMaxPlanSeconds);
    } else if (word.rfind("--", 0) != 0 && given < 2) {
      files[given++] = word;
    } else {
      std::fprintf(stderr, "%s: %s: not understood\n%s", kProgram, word.c_str(), kUsage);
      return 2;
    }
  }
  if (given != 2) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  // As untangle-cli does, after its words (its --help answers before it too), so that the peer runs
  // under the allocator policy ours runs under.
  untangle::keep_freed_memory();
  const untangle::StatusOr<PeerProblem> problem = load_peer_problem(files[0], files[1]);
  if (!problem.is_ok()) {
    std::fprintf(stderr, "%s: %s\n", kProgram, problem.status().message().c_str());
    return 2;
  }
  const RrtPeerResult r = plan_rrt_connect(problem->a.skeleton, problem->body, problem->a.pose, problem->qb, options);
  if (!r.solved) {
    std::fprintf(stderr, "%s: %s -> %s: %s\n", kProgram, files[0].c_str(), files[1].c_str(), r.status.c_str());
    return 1;
  }
  std::printf("%s -> %s: %zu states (planned %d), plan %.1f ms, simplify %.1f ms\n", files[0].c_str(), files[1].c_str(),
              r.path.size(), r.planned_states, r.plan_ms, r.simplify_ms);
  return 0;
}

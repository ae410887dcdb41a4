// untangle-bench-rrt A.glb B.glb [--seed N] [--time-limit S]: the peer planner as a command, so
// that untangle-bench --peers can time it start-up included, as it times untangle-cli. It loads
// both poses, plans with RRT-Connect and simplifies (rrt_peer.h), as the in-process peer does,
// and writes nothing. Exit 0: solved (or --help); 1: no path within the time limit; 2: bad words
// or files. Its --help is also the start-up table's Eigen + OMPL program (startup_figures.h).
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/rrt_peer.h"
#include "bench/rrt_problem.h"

namespace {

constexpr const char* kUsage = "usage: untangle-bench-rrt A.glb B.glb [--seed N] [--time-limit S] | --help\n";

// The whole word as a number in [lo, hi], or exit 2 naming the option.
double number(const char* option, const char* word, double lo, double hi) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(word, &end);
  if (end == word || *end != '\0' || errno != 0 || !(v >= lo && v <= hi)) {
    std::fprintf(stderr, "untangle-bench-rrt: %s %s: not a number in [%g, %g]\n", option, word, lo, hi);
    std::exit(2);
  }
  return v;
}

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
    if ((word == "--seed" || word == "--time-limit") && i + 1 < argc) {
      if (word == "--seed")
        options.seed = static_cast<unsigned>(number("--seed", argv[++i], 0, 4294967295.0));
      else
        options.time_limit = number("--time-limit", argv[++i], 0.001, 3600.0);
    } else if (word.rfind("--", 0) != 0 && given < 2) {
      files[given++] = word;
    } else {
      std::fprintf(stderr, "untangle-bench-rrt: %s: not understood\n%s", word.c_str(), kUsage);
      return 2;
    }
  }
  if (given != 2) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  const untangle::StatusOr<PeerProblem> problem = load_peer_problem(files[0], files[1]);
  if (!problem.is_ok()) {
    std::fprintf(stderr, "untangle-bench-rrt: %s\n", problem.status().message().c_str());
    return 2;
  }
  const RrtPeerResult r = plan_rrt_connect(problem->a.skeleton, problem->body, problem->a.pose, problem->qb, options);
  if (!r.solved) {
    std::fprintf(stderr, "untangle-bench-rrt: %s -> %s: %s\n", files[0].c_str(), files[1].c_str(), r.status.c_str());
    return 1;
  }
  std::printf("%s -> %s: %zu states (planned %d), plan %.1f ms, simplify %.1f ms\n", files[0].c_str(), files[1].c_str(),
              r.path.size(), r.planned_states, r.plan_ms, r.simplify_ms);
  return 0;
}

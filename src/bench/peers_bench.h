#pragma once
// untangle-bench --peers: our interpolate pipeline end to end against OMPL's RRT-Connect + path
// simplifier on the benchmark pairs, one row per pair, medians and the targets beneath.
#include <string>

namespace untangle::bench {

struct PeersOptions {
  std::string bench_dir = "../shared/bench";
  std::string cli;             // the untangle-cli to time as a command; empty: the one beside untangle-bench
  unsigned seed = 1;           // RRT-Connect's and the simplifier's
  double time_limit = 5.0;     // seconds of RRT-Connect planning per pair before it counts as failed
};

// Prints the table; returns the exit code (0, or 2 when a benchmark file or untangle-cli is missing).
int run_peers(const PeersOptions& options);

}  // namespace untangle::bench

#pragma once
// The start-up figures of untangle-bench: how long `untangle-cli --help` takes from fork to exit and
// how many shared objects the loader maps for it, beside a plain Eigen program as it is
// (untangle-bench-plain) and of untangle-cli's size (untangle-bench-plain-sized: the yardstick of
// issue 9's "no slower than a plain Eigen program of the same size"), beside untangle-cli-mesh,
// which loads what every command used to, and beside the peer planner's command
// (untangle-bench-rrt), an Eigen + OMPL program like the one issue 9 measured start-up against.

namespace untangle::bench {

// Runs each program (found next to this one) kStartupRuns times, interleaved, and prints a table.
void print_startup_figures();

}  // namespace untangle::bench

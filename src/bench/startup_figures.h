#pragma once
// The start-up figures of untangle-bench: how long `untangle-cli --help` takes from fork to exit and
// how many shared objects the loader maps for it, beside a plain Eigen program of about its size
// (untangle-bench-plain) and beside untangle-cli-mesh, which loads what every command used to.

namespace untangle::bench {

// Runs each program (found next to this one) kStartupRuns times, interleaved, and prints a table.
void print_startup_figures();

}  // namespace untangle::bench

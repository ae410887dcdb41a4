#pragma once
// The front of untangle-cli and of untangle-cli-mesh: --help, the options, and the command table.
#include <functional>
#include <string>
#include <vector>

#include "cli/options.h"

namespace untangle::cli {

struct Command {
  std::string name;                           // the word after the program's name
  std::function<int(const Options&)> run;     // returns the exit code (report.h)
};

// For --help / -h / help (after a command too: `repair --help`), prints usage and returns true.
// main asks it first, before the allocator's settings and the command table: --help is the
// start-up yardstick (untangle-bench), and those cost it 0.04 of its 3 ms on the project's VM.
bool answered_help(int argc, char** argv);

// Parses the options and runs the named command; main has answered --help (answered_help) before.
// A bad option or an unknown command is reported with the usage, exit 2.
int run_command_line(int argc, char** argv, const std::vector<Command>& commands);

}  // namespace untangle::cli

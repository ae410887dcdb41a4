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

// Prints usage for --help / -h / help; otherwise parses the options and runs the named command.
// A bad option or an unknown command is reported with the usage, exit 2.
int run_command_line(int argc, char** argv, const std::vector<Command>& commands);

}  // namespace untangle::cli

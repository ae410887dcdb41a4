#include "cli/command_line.h"

#include <cstdio>

#include "cli/report.h"

namespace untangle::cli {

namespace {

// `untangle-cli --help`, `untangle-cli help`, and `--help` after a command (`repair --help`), which
// is where a user of git or cmake types it.
bool asks_for_help(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "help") return true;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--help" || word == "-h") return true;
  }
  return false;
}

}  // namespace

bool answered_help(int argc, char** argv) {
  if (!asks_for_help(argc, argv)) return false;
  std::fputs(usage(), stdout);
  return true;
}

int run_command_line(int argc, char** argv, const std::vector<Command>& commands) {
  std::string error;
  const auto options = parse_options(argc, argv, error);
  if (!options) {
    std::fprintf(stderr, "untangle-cli: %s\n%s", error.c_str(), usage());
    return kExitBadInput;
  }
  for (const Command& command : commands)
    if (command.name == options->command) return command.run(*options);
  std::fprintf(stderr, "untangle-cli: unknown command '%s'\n%s", options->command.c_str(), usage());
  return kExitBadInput;
}

}  // namespace untangle::cli

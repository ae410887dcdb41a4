#include "cli/command_line.h"

#include <cstdio>

#include "cli/report.h"

namespace untangle::cli {

namespace {

bool asks_for_help(int argc, char** argv) {
  if (argc < 2) return false;
  const std::string word = argv[1];
  return word == "--help" || word == "-h" || word == "help";
}

}  // namespace

int run_command_line(int argc, char** argv, const std::vector<Command>& commands) {
  if (asks_for_help(argc, argv)) {
    std::printf("%s", usage());
    return kExitOk;
  }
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

#pragma once
// Runs a program the way a shell would, for wall-clock timing of a whole command (start-up included).
#include <string>
#include <vector>

namespace untangle::bench {

struct CommandRun {
  bool started = false;  // false: the program could not be run at all (see error)
  int exit_code = -1;    // -1 when it did not exit normally
  double wall_ms = 0.0;  // from spawning it to reaping it
  std::string error;
};

// argv[0] is the program's path. Its stdout goes to /dev/null; its stderr stays the caller's, so
// that a failing command says why.
CommandRun run_command(const std::vector<std::string>& argv);

// The folder of the running executable (from /proc/self/exe), where the build puts untangle-cli too.
std::string own_folder();

}  // namespace untangle::bench

#include "cli/cli_runner.h"

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "io/glb_edit.h"

namespace untangle::test {

CliRun run_cli(const std::string& arguments) { return run_cli_via("", arguments); }

CliRun run_cli_via(const std::string& wrapper, const std::string& arguments) {
  const std::string dir = make_temp_dir("cli-run");
  const std::string out = dir + "/out.txt", err = dir + "/err.txt";
  const std::string command =
      (wrapper.empty() ? "" : wrapper + " ") + std::string(UNTANGLE_CLI) + " " + arguments + " >" + out + " 2>" + err;
  const int status = std::system(command.c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = read_text(out);
  run.err = read_text(err);
  run.summary = nlohmann::json::parse(run.out, nullptr, false);
  return run;
}

}  // namespace untangle::test

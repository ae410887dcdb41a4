#pragma once
// Runs the built untangle-cli as a user would and reads back its exit code, JSON line and output.
#include <string>

#include <nlohmann/json.hpp>

namespace untangle::test {

struct CliRun {
  int exit_code = -1;
  std::string out;   // stdout
  std::string err;   // stderr
  nlohmann::json summary;  // stdout parsed when it is one JSON line
};

// `arguments` is appended to the binary's path as is (quote paths with spaces yourself).
CliRun run_cli(const std::string& arguments);
// The same behind a wrapper command (`timeout 30`, `env X=1`) put in front of the binary.
CliRun run_cli_via(const std::string& wrapper, const std::string& arguments);

}  // namespace untangle::test

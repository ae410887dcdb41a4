#pragma once
// The Khronos glTF validator (tests/tools/validate.mjs) run on a file, for the tests of what
// Untangle writes (test modules built with NODE_PROGRAM and UNTANGLE_TOOLS_DIR). On CI it must be
// there (install-deps.sh installs it), so a missing one fails the test; elsewhere the test skips,
// saying how to get it.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace untangle::test {

// Whether node and the validator are installed; on CI their absence is a failure too.
inline bool validator_ready() {
  namespace fs = std::filesystem;
  const std::string node = NODE_PROGRAM;
  if (!node.empty() && node.find("NOTFOUND") == std::string::npos &&
      fs::exists(fs::path(UNTANGLE_TOOLS_DIR) / "node_modules" / "gltf-validator"))
    return true;
  if (std::getenv("CI") != nullptr) ADD_FAILURE() << "node or gltf-validator missing: run third_party/install-deps.sh";
  return false;
}

// Runs the validator on `path`: its exit code (0: no error; -1: it did not exit), and in `log`
// what it printed (first "PATH: N errors, N warnings, ...").
inline int run_validator(const std::string& path, std::string& log) {
  const std::string out = path + ".validate.log";
  const std::string command = "'" + std::string(NODE_PROGRAM) + "' '" + UNTANGLE_TOOLS_DIR + "/validate.mjs' '" + path +
                              "' > '" + out + "' 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  log = text.str();
  std::filesystem::remove(out);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// What the validator printed about `path`, failing the test when it found an error.
inline std::string validator_report(const std::string& path) {
  std::string log;
  EXPECT_EQ(run_validator(path, log), 0) << log;
  return log;
}

}  // namespace untangle::test

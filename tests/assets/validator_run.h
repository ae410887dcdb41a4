#pragma once
// The Khronos glTF validator (tests/tools/validate.mjs) run on a file, for the asset tests. On CI
// it must be there (install-deps.sh installs it), so a missing one fails the test; elsewhere the
// test skips, saying how to get it.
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

// What the validator printed about `path` (first "PATH: N errors, N warnings, ..."), failing the
// test when it exited with an error.
inline std::string validator_report(const std::string& path) {
  const std::string log = path + ".validate.log";
  const std::string command = "'" + std::string(NODE_PROGRAM) + "' '" + UNTANGLE_TOOLS_DIR + "/validate.mjs' '" + path +
                              "' > '" + log + "' 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(log);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text.str();
  return text.str();
}

}  // namespace untangle::test

#include "cli/mesh_helper.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "cli/report.h"

namespace untangle::cli {

namespace {

// Where this program's binary is (the kernel's word for it, not argv[0], which may be a bare name
// found on PATH or anything the caller chose); empty if the kernel does not say.
std::filesystem::path own_directory() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : self.parent_path();
}

}  // namespace

int exec_mesh_helper(char** argv, bool json) {
  const std::filesystem::path directory = own_directory();
  const std::string helper = (directory / kMeshHelperName).string();
  int error = ENOENT;
  if (!directory.empty()) {
    std::vector<char*> arguments{const_cast<char*>(helper.c_str())};
    for (char** word = argv + 1; *word; ++word) arguments.push_back(*word);
    arguments.push_back(nullptr);
    std::fflush(nullptr);  // nothing buffered may be lost or printed twice across the exec
    execv(helper.c_str(), arguments.data());
    error = errno;
  }
  const std::string where = directory.empty() ? std::string("beside untangle-cli") : helper;
  return report_error(invalid_input(std::string(argv[1]) + " runs in " + kMeshHelperName + ", which could not be started (" +
                                    where + ": " + std::strerror(error) + "); it is built and installed next to untangle-cli"),
                      json);
}

}  // namespace untangle::cli

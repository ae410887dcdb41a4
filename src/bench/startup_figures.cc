#include "bench/startup_figures.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace untangle::bench {

namespace {

// Enough runs for a stable median on a shared machine: at 100 the medians of the same programs
// moved by 0.05 ms from run to run, more than the differences the table is for. 400 runs of the
// five programs take about 14 s.
constexpr int kStartupRuns = 400;

struct Program {
  const char* label;
  std::string path;
  std::vector<double> ms;
};

// Milliseconds from fork to exit of `path --help` (its output discarded); negative if it failed.
double time_help(const std::string& path) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return -1.0;
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) dup2(null, STDOUT_FILENO);
    char* const arguments[] = {const_cast<char*>(path.c_str()), const_cast<char*>("--help"), nullptr};
    execv(path.c_str(), arguments);
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1.0;
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The shared objects the dynamic loader maps for `path` (what ldd lists: the loader asked to trace
// instead of run), the vDSO and the loader itself included.
int shared_objects(const std::string& path) {
  FILE* pipe = popen(("LD_TRACE_LOADED_OBJECTS=1 '" + path + "' 2>/dev/null").c_str(), "r");
  if (!pipe) return -1;
  int lines = 0;
  for (int c; (c = std::fgetc(pipe)) != EOF;) lines += c == '\n';
  return pclose(pipe) == 0 ? lines : -1;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

void print_startup_figures() {
  std::error_code error;
  const std::filesystem::path here = std::filesystem::read_symlink("/proc/self/exe", error).parent_path();
  std::vector<Program> programs = {
      {"plain Eigen program (untangle-bench-plain)", (here / "untangle-bench-plain").string(), {}},
      {"the same with untangle-cli's code (-plain-sized)", (here / "untangle-bench-plain-sized").string(), {}},
      {"untangle-cli", (here / "untangle-cli").string(), {}},
      {"untangle-cli-mesh (all libraries)", (here / "untangle-cli-mesh").string(), {}},
      {"Eigen + OMPL program (untangle-bench-rrt)", (here / "untangle-bench-rrt").string(), {}}};
  // Interleaved, so that a busy moment of the machine falls on every program alike.
  for (int run = 0; run < kStartupRuns; ++run)
    for (Program& p : programs) p.ms.push_back(time_help(p.path));
  std::printf("\nstart-up: `PROGRAM --help`, fork to exit, %d runs each, interleaved\n", kStartupRuns);
  std::printf("%-50s %10s %8s %8s %14s\n", "program", "median ms", "min ms", "MB", "shared objects");
  for (const Program& p : programs) {
    if (std::any_of(p.ms.begin(), p.ms.end(), [](double ms) { return ms < 0.0; })) {
      std::printf("%-50s did not run (%s)\n", p.label, p.path.c_str());
      continue;
    }
    const auto bytes = std::filesystem::file_size(p.path, error);
    std::printf("%-50s %10.2f %8.2f %8.2f %14d\n", p.label, median(p.ms), *std::min_element(p.ms.begin(), p.ms.end()),
                error ? -1.0 : static_cast<double>(bytes) / 1e6, shared_objects(p.path));
  }
  std::printf("target: untangle-cli --help no slower than the plain program of its size\n");
}

}  // namespace untangle::bench

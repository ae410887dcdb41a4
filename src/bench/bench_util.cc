#include "bench/bench_util.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace untangle::bench {

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

io::Character load_or_die(const std::string& path) {
  // The benchmarks pose capsules only, as untangle-cli's solving commands do.
  StatusOr<io::Character> c = io::load_character(path, {}, {}, io::kCapsulesOnly);
  if (!c.is_ok()) {
    std::fprintf(stderr, "untangle-bench: %s\n", c.status().message().c_str());
    std::exit(2);
  }
  return std::move(c.value());
}

std::string pose_file(const std::string& dir, const char* folder, int i) {
  char name[64];
  std::snprintf(name, sizeof name, "/%s/pose_%03d.glb", folder, i);
  return dir + name;
}

const char* value_of(const char* program, const char* usage, int argc, char** argv, int& i) {
  if (i + 1 >= argc) {
    std::fprintf(stderr, "%s: %s needs a value\n%s", program, argv[i], usage);
    std::exit(2);
  }
  return argv[++i];
}

double number_of(const char* program, const char* usage, int argc, char** argv, int& i, double lo, double hi) {
  const char* flag = argv[i];
  const char* word = value_of(program, usage, argc, argv, i);
  char* end = nullptr;
  const double x = std::strtod(word, &end);
  if (end == word || *end != '\0' || !(x >= lo && x <= hi)) {
    std::fprintf(stderr, "%s: %s takes a number in [%.10g, %.10g], not '%s'\n", program, flag, lo, hi, word);
    std::exit(2);
  }
  return x;
}

}  // namespace untangle::bench

// libFuzzer's entry (built by the fuzz preset only): the load path on every input, and an abort —
// which libFuzzer saves as a finding — when one of the harness's rules breaks.
#include <cstdio>
#include <cstdlib>

#include "load_path_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const untangle::fuzz::LoadPathOutcome outcome = untangle::fuzz::run_load_path(data, size);
  if (!outcome.violation.empty()) {
    std::fprintf(stderr, "load-path rule broken: %s\n", outcome.violation.c_str());
    std::abort();
  }
  return 0;
}

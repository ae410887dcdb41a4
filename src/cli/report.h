#pragma once
// What a subcommand tells the user: a human sentence on stderr/stdout, or one line of JSON, and
// the exit code (0 done, 1 penetration found, 2 bad input, 3 solver fell short).
#include <string>
#include <vector>

#include "core/status.h"

namespace untangle::cli {

enum ExitCode { kExitOk = 0, kExitPenetration = 1, kExitBadInput = 2, kExitSolverFailed = 3 };

// A summary is a flat JSON object built field by field, printed on one line.
class Summary {
 public:
  Summary();
  ~Summary();
  Summary(const Summary&) = delete;
  Summary& operator=(const Summary&) = delete;

  void set(const std::string& key, double value);
  void set(const std::string& key, int value);
  void set(const std::string& key, bool value);
  void set(const std::string& key, const std::string& value);
  void set(const std::string& key, const std::vector<std::string>& values);
  // Appends `item` as one object to the array `key` (made on first use).
  void append(const std::string& key, const Summary& item);
  std::string json() const;

 private:
  struct Impl;
  Impl* impl_;
};

// Prints the error (as JSON with --json) and returns the exit code its status calls for.
int report_error(const Status& status, bool json);

// Prints the summary as JSON (--json) or the human line, and returns `code`.
int report(const Summary& summary, const std::string& human, bool json, int code);

}  // namespace untangle::cli

#pragma once
// Whole-string number parsing for command-line flags and scripts: "12", "-3.5" parse; "12abc",
// "", " 7", "1e999" and out-of-range values do not (atoi would silently take 12 or 0).
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <string>

namespace untangle::app {

inline bool parse_int(const std::string& text, int* out) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return false;
  errno = 0;
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || value < INT_MIN || value > INT_MAX) return false;
  *out = int(value);
  return true;
}

inline bool parse_double(const std::string& text, double* out) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return false;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (errno != 0 || *end != '\0' || !std::isfinite(value)) return false;
  *out = value;
  return true;
}

}  // namespace untangle::app

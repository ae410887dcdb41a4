#include "io/json_scan.h"

namespace untangle::io {

JsonScan scan_json(const char* text, size_t size, int max_depth) {
  JsonScan out;
  int depth = 0;
  bool in_string = false, escaped = false;
  // Inside the top-level object (depth 1): whether the next string is a key, whether a value
  // follows the last ':', and the key being read.
  bool expect_key = false, expect_value = false, reading_key = false;
  std::string key;
  for (size_t i = 0; i < size; ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
        if (reading_key) {
          reading_key = false;
          expect_key = false;
        }
        continue;
      }
      if (reading_key) key += c;
      continue;
    }
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (depth == 1 && expect_value) {
      out.top_members.push_back({key, c});
      expect_value = false;
    }
    switch (c) {
      case '"':
        in_string = true;
        if (depth == 1 && expect_key) {
          reading_key = true;
          key.clear();
        }
        break;
      case '{':
      case '[':
        if (++depth > max_depth) {
          out.too_deep = true;
          out.too_deep_at = i;
          out.too_deep_in = out.top_members.empty() ? "" : out.top_members.back().key;
          return out;
        }
        if (depth == 1) expect_key = c == '{';
        break;
      case '}':
      case ']':
        if (depth > 0) --depth;
        break;
      case ':':
        if (depth == 1) expect_value = true;
        break;
      case ',':
        if (depth == 1) expect_key = true;
        break;
      default:
        break;
    }
  }
  return out;
}

}  // namespace untangle::io

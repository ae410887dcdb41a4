#include "io/json_scan.h"

namespace untangle::io {

namespace {

// One open array or object of the scan.
struct Level {
  bool object = false;
  bool expect_key = false;    // object: the next string is a key
  bool expect_value = true;   // array: the next token starts an element
  std::string key;            // object: the last key read
  size_t elements = 0;        // array: elements begun so far
};

// Whether `levels` (the arrays and objects open, outermost first) are the top-level object's
// "skins" array, one skin object in it and that skin's "joints" array.
bool in_skin_joints(const std::vector<Level>& levels) {
  return levels.size() == 4 && levels[0].object && levels[0].key == "skins" && !levels[1].object &&
         levels[2].object && levels[2].key == "joints" && !levels[3].object;
}

}  // namespace

JsonScan scan_json(const char* text, size_t size, int max_depth) {
  JsonScan out;
  std::vector<Level> levels;
  bool in_string = false, escaped = false, reading_key = false;
  bool top_value = false;  // a value of the top-level object follows the last ':'
  for (size_t i = 0; i < size; ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
        reading_key = false;
        continue;
      }
      if (reading_key) levels.back().key += c;
      continue;
    }
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (levels.size() == 1 && top_value) {
      out.top_members.push_back({levels[0].key, c});
      top_value = false;
    }
    if (!levels.empty() && !levels.back().object && levels.back().expect_value && c != ']') {
      ++levels.back().elements;
      levels.back().expect_value = false;
    }
    switch (c) {
      case '"':
        in_string = true;
        if (!levels.empty() && levels.back().object && levels.back().expect_key) {
          reading_key = true;
          levels.back().expect_key = false;
          levels.back().key.clear();
        }
        break;
      case '{':
      case '[':
        if (static_cast<int>(levels.size()) + 1 > max_depth) {
          out.too_deep = true;
          out.too_deep_at = i;
          out.too_deep_in = out.top_members.empty() ? "" : out.top_members.back().key;
          return out;
        }
        levels.push_back({c == '{', c == '{', true, {}, 0});
        break;
      case '}':
      case ']':
        if (in_skin_joints(levels) && levels.back().elements > out.largest_skin_joints)
          out.largest_skin_joints = levels.back().elements;
        if (!levels.empty()) levels.pop_back();
        break;
      case ':':
        if (levels.size() == 1) top_value = true;
        break;
      case ',':
        if (!levels.empty()) (levels.back().object ? levels.back().expect_key : levels.back().expect_value) = true;
        break;
      default:
        break;
    }
  }
  return out;
}

}  // namespace untangle::io

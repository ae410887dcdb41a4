// A node's extras as written. tinygltf's Value drops null, [] and {} at every level, so
// `"limits_deg": []` reads as no limits at all, and [[0, 0], [], [0, 0], [0, 0]] as three ranges:
// what the Value lost is looked for in the extras' JSON text, which the Document keeps.
#include <nlohmann/json.hpp>

#include "io/read_parts.h"

namespace untangle::io {

namespace {

// null, [] or {} anywhere in `v`: what the Value would have dropped.
bool holds_dropped(const nlohmann::json& v) {
  if (v.is_null()) return true;
  if (!v.is_array() && !v.is_object()) return false;
  if (v.empty()) return true;
  for (const nlohmann::json& x : v)
    if (holds_dropped(x)) return true;
  return false;
}

}  // namespace

bool extras_dropped_in(const tinygltf::Node& node, const char* key) {
  const std::string& text = node.extras_json_string;
  // The text is tinygltf's compact dump of the parsed extras, which spells every key out
  // unescaped and every dropped value as null, [] or {}: a text that never spells `key`, or none
  // of those, lost nothing of it, and is not parsed a second time (that parse was nine tenths of
  // reading a joint's extras: 1.1M of the 15M instructions a bench pose's load takes).
  if (text.find(key) == std::string::npos) return false;
  if (text.find("null") == std::string::npos && text.find("[]") == std::string::npos &&
      text.find("{}") == std::string::npos)
    return false;
  // Unreadable text was refused by the parser already; it holds nothing here.
  const nlohmann::json extras = nlohmann::json::parse(text, nullptr, false);
  return extras.is_object() && extras.contains(key) && holds_dropped(extras[key]);
}

}  // namespace untangle::io

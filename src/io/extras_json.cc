// A node's extras as written. tinygltf's Value drops null, [] and {} at every level, so
// `"limits_deg": []` reads as no limits at all, and [[0, 0], [], [0, 0], [0, 0]] as three ranges:
// the shape of what the file says is judged on its JSON text, which the Document keeps.
#include <nlohmann/json.hpp>

#include "io/read_parts.h"

namespace untangle::io {

namespace {

// The member `key` of the node's extras as written; null json when the extras or the member are
// absent (or the text is unreadable, which the parser would have refused already).
nlohmann::json written_member(const tinygltf::Node& node, const char* key, bool* present) {
  *present = false;
  if (node.extras_json_string.empty()) return nullptr;
  const nlohmann::json extras = nlohmann::json::parse(node.extras_json_string, nullptr, false);
  if (!extras.is_object() || !extras.contains(key)) return nullptr;
  *present = true;
  return extras[key];
}

}  // namespace

bool extras_written_with(const tinygltf::Node& node, const char* key) {
  bool present = false;
  written_member(node, key, &present);
  return present;
}

bool extras_number_table(const tinygltf::Node& node, const char* key, size_t rows, size_t columns) {
  bool present = false;
  const nlohmann::json v = written_member(node, key, &present);
  if (!present || !v.is_array() || v.size() != rows) return false;
  for (const nlohmann::json& row : v) {
    if (!row.is_array() || row.size() != columns) return false;
    for (const nlohmann::json& x : row)
      if (!x.is_number()) return false;
  }
  return true;
}

}  // namespace untangle::io

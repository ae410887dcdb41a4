// A node's extras as written. tinygltf's Value drops null, [] and {} at every level, so
// `"limits_deg": []` reads as no limits at all, and [[0, 0], [], [0, 0], [0, 0]] as three ranges:
// the shape of what the file says is judged on its JSON text, which the Document keeps.
#include <nlohmann/json.hpp>

#include "io/read_parts.h"

namespace untangle::io {

WrittenMember extras_number_table(const tinygltf::Node& node, const char* key, size_t rows, size_t columns) {
  const std::string& text = node.extras_json_string;
  // The text is tinygltf's dump of the parsed extras, which spells every key out unescaped: one
  // that never spells `key` cannot hold it, and is not parsed a second time.
  if (text.find(key) == std::string::npos) return WrittenMember::kAbsent;
  // Unreadable text was refused by the parser already; it holds nothing here.
  const nlohmann::json extras = nlohmann::json::parse(text, nullptr, false);
  if (!extras.is_object() || !extras.contains(key)) return WrittenMember::kAbsent;
  const nlohmann::json& v = extras[key];
  if (!v.is_array() || v.size() != rows) return WrittenMember::kOther;
  for (const nlohmann::json& row : v) {
    if (!row.is_array() || row.size() != columns) return WrittenMember::kOther;
    for (const nlohmann::json& x : row)
      if (!x.is_number()) return WrittenMember::kOther;
  }
  return WrittenMember::kTable;
}

}  // namespace untangle::io

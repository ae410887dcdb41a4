#include "io/written_json.h"

#include <cstdint>
#include <cstring>
#include <exception>
#include <nlohmann/json.hpp>

namespace untangle::io {

namespace {

// GLB framing (glTF 2.0, 4.4): a 12-byte header, then the JSON chunk's length and type and the
// JSON itself, padded with spaces to 4 bytes; the binary chunk follows.
constexpr size_t kGlbHeader = 12;
constexpr size_t kChunkHeader = 8;
constexpr size_t kChunkAlignment = 4;

uint32_t read_u32(const std::string& b, size_t at) {
  uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);  // little-endian, as glb is (and this machine)
  return v;
}
void write_u32(std::string& b, size_t at, uint32_t v) { std::memcpy(&b[at], &v, 4); }

// Returns whether some null was replaced.
bool nulls_to_objects(nlohmann::ordered_json& j) {
  bool changed = false;
  if (!j.is_object()) return false;
  for (auto& [key, value] : j.items()) {
    if (!value.is_array()) continue;
    for (auto& element : value)
      if (element.is_null()) {
        element = nlohmann::ordered_json::object();
        changed = true;
      }
  }
  return changed;
}

}  // namespace

Status restore_empty_objects(std::string& bytes, bool binary, bool pretty, const std::string& out) {
  size_t json_at = 0, json_length = bytes.size();
  if (binary) {
    if (bytes.size() < kGlbHeader + kChunkHeader) return io_error(out + ": serialising glTF gave a truncated glb");
    json_at = kGlbHeader + kChunkHeader;
    json_length = read_u32(bytes, kGlbHeader);
    if (json_length > bytes.size() - json_at) return io_error(out + ": serialising glTF gave a truncated glb");
  }
  const std::string text = bytes.substr(json_at, json_length);
  if (text.find("null") == std::string::npos) return Status::ok();  // the common case: nothing to parse
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(text);
  } catch (const std::exception& e) {
    return io_error(out + ": serialising glTF gave JSON that does not parse: " + e.what());
  }
  if (!nulls_to_objects(j)) return Status::ok();
  std::string repaired = j.dump(pretty ? 2 : -1);
  if (!binary) {
    bytes = std::move(repaired);
    return Status::ok();
  }
  repaired.append((kChunkAlignment - repaired.size() % kChunkAlignment) % kChunkAlignment, ' ');
  std::string glb = bytes.substr(0, json_at) + repaired + bytes.substr(json_at + json_length);
  write_u32(glb, kGlbHeader, static_cast<uint32_t>(repaired.size()));
  write_u32(glb, 8, static_cast<uint32_t>(glb.size()));  // the header's total length
  bytes = std::move(glb);
  return Status::ok();
}

}  // namespace untangle::io

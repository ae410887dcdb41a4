// Reading a file into a Document: the bytes, the glb container checks, then tinygltf's parser.
#include <cctype>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "io/document.h"

namespace untangle::io {

namespace {

namespace fs = std::filesystem;

// Keeps images encoded: Untangle never looks at pixels, and decoding would both cost time and
// lose the original bytes. Images from a data URI are the only ones whose bytes would otherwise be
// lost (tinygltf drops the URI), so those are kept in Image::image.
bool keep_encoded_image(tinygltf::Image* image, const int /*index*/, std::string* /*err*/, std::string* /*warn*/,
                        int /*req_width*/, int /*req_height*/, const unsigned char* bytes, int size, void* /*user*/) {
  if (image->bufferView < 0 && image->uri.empty() && bytes != nullptr && size > 0) {
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
  }
  return true;
}

uint32_t read_u32(const std::vector<unsigned char>& b, size_t at) {
  uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;  // glb is little-endian, like every machine Untangle builds on
}

// The glb container: tinygltf checks it too, but its messages do not say what is cut.
Status check_glb(const std::vector<unsigned char>& b, const std::string& path) {
  const size_t size = b.size();
  if (size < 12) return file_error(path, "truncated glb: " + std::to_string(size) + " bytes, less than its 12-byte header");
  const uint32_t version = read_u32(b, 4), length = read_u32(b, 8);
  if (version != 2)
    return file_error(path, "glb version " + std::to_string(version) + ": Untangle reads glTF 2.0 only");
  if (length > size)
    return file_error(path, "truncated glb: its header says " + std::to_string(length) + " bytes, the file has " +
                                std::to_string(size));
  if (length < 20) return file_error(path, "glb without a JSON chunk");
  const uint32_t json_length = read_u32(b, 12), json_type = read_u32(b, 16);
  if (json_type != 0x4E4F534A) return file_error(path, "glb whose first chunk is not JSON");
  if (uint64_t(20) + json_length > length)
    return file_error(path, "truncated glb: the JSON chunk declares " + std::to_string(json_length) +
                                " bytes, only " + std::to_string(length - 20) + " are there");
  const uint64_t bin_at = 20 + uint64_t(json_length);
  if (bin_at < length) {
    if (bin_at + 8 > length) return file_error(path, "truncated glb: the BIN chunk header is cut");
    const uint32_t bin_length = read_u32(b, bin_at);
    if (bin_at + 8 + bin_length > length)
      return file_error(path, "truncated glb: the BIN chunk declares " + std::to_string(bin_length) + " bytes, only " +
                                  std::to_string(length - bin_at - 8) + " are there");
  }
  return Status::ok();
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  for (char& c : s)
    if (c == '\n') c = ';';
  return s;
}

}  // namespace

StatusOr<std::shared_ptr<Document>> read_document(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return Status(StatusCode::kNotFound, path + ": no such file");
  if (fs::is_directory(st)) return io_error(path + ": is a directory, not a glTF file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return io_error(path + ": cannot be opened for reading");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return io_error(path + ": reading failed");
  if (bytes.empty()) return file_error(path, "empty file, not glTF");
  // tinygltf takes 32-bit lengths; glb cannot be larger anyway.
  if (bytes.size() >= std::numeric_limits<uint32_t>::max()) return file_error(path, "larger than 4 GB, not glTF");

  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (binary) {
    const Status s = check_glb(bytes, path);
    if (!s.is_ok()) return s;
  } else {
    size_t i = 0;
    while (i < bytes.size() && std::isspace(bytes[i])) ++i;
    if (i == bytes.size() || bytes[i] != '{') return file_error(path, "not a glTF file (neither glb nor glTF JSON)");
  }

  auto doc = std::make_shared<Document>();
  doc->path = path;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&keep_encoded_image, nullptr);
  std::string err, warn;
  const std::string base_dir = fs::path(path).parent_path().string();
  bool ok = false;
  try {
    if (binary)
      ok = loader.LoadBinaryFromMemory(&doc->model, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()),
                                       base_dir);
    else
      ok = loader.LoadASCIIFromString(&doc->model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                      static_cast<unsigned>(bytes.size()), base_dir);
  } catch (const std::exception& e) {
    // tinygltf parses with a JSON library that may throw on malformed input.
    return file_error(path, std::string("not a valid glTF file: ") + e.what());
  }
  if (!ok) return file_error(path, "not a valid glTF file: " + trim(err.empty() ? warn : err));
  if (!warn.empty()) doc->notes.push_back("glTF parser: " + trim(warn));
  return doc;
}

}  // namespace untangle::io

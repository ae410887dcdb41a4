// Reading a file into a Document: the bytes, the glb container checks, then tinygltf's parser.
// The external files a glTF names (buffers, images) are read through callbacks that admit only
// regular files inside the glTF file's own folder: a file from elsewhere could carry /etc/passwd
// into a motion the user shares, and a FIFO or device would hang or never end.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>

#include "io/document.h"
#include "io/json_scan.h"

namespace untangle::io {

namespace {

namespace fs = std::filesystem;

// The largest file read, the glTF file itself or an external buffer or image: far beyond any
// character's (the benchmark rig is 0.2 MB), and a bound on the memory a file can make the reader
// take. Checked with stat, before a byte is read.
constexpr uint64_t kMaxFileBytes = uint64_t(512) << 20;
static_assert(kMaxFileBytes < std::numeric_limits<uint32_t>::max(), "tinygltf takes 32-bit lengths");

// Deepest nesting of JSON arrays and objects read. glTF's own structure needs 7 levels; the rest
// is room for extras and extensions, which tinygltf parses recursively (15,000 levels would take
// the stack of a thread).
constexpr int kMaxJsonDepth = 64;

// What the file-system callbacks need: where the glTF file lies, and the first URI they refused.
struct ExternalFiles {
  std::string base_prefix;  // the absolute folder handed to tinygltf, with a trailing '/'
  fs::path canonical_base;  // the same with symbolic links resolved
  std::string refusal;      // why the first refused URI was refused ("" while none was)
};

// Why `uri` (as tinygltf hands it over, percent-decoded) may not be read, or "" when it is a path
// that stays inside the folder by its words alone.
std::string uri_words_refusal(const std::string& uri) {
  if (uri.find('\0') != std::string::npos) return "holds a NUL character";
  // A scheme ("file:", "http:", "C:") is letters, digits, '+', '-', '.' before a ':', led by a letter.
  size_t i = 0;
  while (i < uri.size() && (std::isalnum(static_cast<unsigned char>(uri[i])) || uri[i] == '+' || uri[i] == '-' || uri[i] == '.'))
    ++i;
  const bool has_scheme = i > 0 && i < uri.size() && uri[i] == ':' && std::isalpha(static_cast<unsigned char>(uri[0]));
  // tinygltf decodes the data URIs it knows before asking for a file; any other reaches here.
  if (has_scheme && uri.compare(0, 5, "data:") == 0)
    return "is a data: URI that is not base64 data of a type glTF uses (application/octet-stream, "
           "application/gltf-buffer, image/png, image/jpeg)";
  if (has_scheme)
    return "is a '" + uri.substr(0, i + 1) + "' URI (only relative paths and data: URIs are read)";
  if (uri[0] == '/' || uri[0] == '\\') return "is an absolute path";
  // Lexically: every ".." must close a folder the URI opened itself.
  int depth = 0;
  for (size_t at = 0; at <= uri.size();) {
    const size_t end = std::min(uri.find_first_of("/\\", at), uri.size());
    const std::string part = uri.substr(at, end - at);
    if (part == "..") {
      if (--depth < 0) return "leads out of the folder with '..'";
    } else if (!part.empty() && part != ".") {
      ++depth;
    }
    at = end + 1;
  }
  return "";
}

std::string file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "of an unknown kind";
}

// tinygltf asks whether JoinPath(base, uri) exists before reading it. Every refusal is recorded
// (tinygltf only warns about a missing image), and the caller turns it into the error.
bool external_file_exists(const std::string& abs_path, void* user) {
  auto* files = static_cast<ExternalFiles*>(user);
  auto refuse = [&](const std::string& uri, const std::string& why) {
    if (files->refusal.empty()) files->refusal = "the external file URI '" + uri + "' " + why;
    return false;
  };
  // tinygltf also tries the URI against the working directory ("./uri"): never read from there.
  if (abs_path.compare(0, files->base_prefix.size(), files->base_prefix) != 0) return false;
  const std::string uri = abs_path.substr(files->base_prefix.size());
  if (uri.empty()) return false;
  if (const std::string why = uri_words_refusal(uri); !why.empty())
    return refuse(uri, why + ": a glTF file may name only files inside its own folder");
  struct stat st {};
  // stat, not open: opening a FIFO waits for a writer, and opening some devices acts on them.
  if (::stat(abs_path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) return false;  // missing: tinygltf says so
    return refuse(uri, std::string("cannot be examined: ") + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode)) return refuse(uri, "is " + file_kind(st.st_mode) + ", not a regular file");
  if (static_cast<uint64_t>(st.st_size) > kMaxFileBytes)
    return refuse(uri, "is " + std::to_string(st.st_size >> 20) + " MB, more than the " +
                           std::to_string(kMaxFileBytes >> 20) + " MB Untangle reads");
  std::error_code ec;
  const fs::path real = fs::canonical(abs_path, ec);
  if (ec) return refuse(uri, "cannot be resolved: " + ec.message());
  const auto base_end =
      std::mismatch(files->canonical_base.begin(), files->canonical_base.end(), real.begin(), real.end()).first;
  if (base_end != files->canonical_base.end())
    return refuse(uri, "leads out of the glTF file's folder through a symbolic link (to " + real.string() + ")");
  return true;
}

// No expansion of '~' or variables: a URI means its words.
std::string keep_path(const std::string& path, void* /*user*/) { return path; }

// Reads a file external_file_exists admitted. Opened without blocking and checked again on the
// open descriptor, in case the name was swapped for a FIFO or a device in between.
bool read_external_file(std::vector<unsigned char>* out, std::string* err, const std::string& abs_path, void* user) {
  auto* files = static_cast<ExternalFiles*>(user);
  const std::string uri = abs_path.substr(std::min(files->base_prefix.size(), abs_path.size()));
  auto fail = [&](const std::string& why) {
    if (files->refusal.empty()) files->refusal = "the external file URI '" + uri + "' " + why;
    if (err) *err += why;
    return false;
  };
  const int fd = ::open(abs_path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return fail(std::string("cannot be opened: ") + std::strerror(errno));
  struct stat st {};
  bool ok = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && static_cast<uint64_t>(st.st_size) <= kMaxFileBytes;
  if (!ok) {
    ::close(fd);
    return fail("changed into something that is not a regular file of at most " +
                std::to_string(kMaxFileBytes >> 20) + " MB while it was being opened");
  }
  out->resize(static_cast<size_t>(st.st_size));
  size_t done = 0;
  while (ok && done < out->size()) {
    const ssize_t n = ::read(fd, out->data() + done, out->size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ok = false;
    else done += static_cast<size_t>(n);
  }
  ::close(fd);
  if (!ok) return fail("could not be read to its end");
  return true;
}

bool refuse_writing(std::string* err, const std::string& /*path*/, const std::vector<unsigned char>& /*bytes*/,
                    void* /*user*/) {
  if (err) *err += "the reader writes no files";
  return false;
}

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

// tinygltf quotes whole values in its messages (a data URI of a hundred megabytes among them):
// a longer line keeps its head and its tail, which says what the value was for.
constexpr size_t kMaxParserLineHead = 150;
constexpr size_t kMaxParserLineTail = 50;

// tinygltf's message as one line: its lines joined by ';', each one shortened as above.
std::string trim(const std::string& s) {
  std::string out;
  for (size_t at = 0; at < s.size();) {
    const size_t end = std::min(s.find('\n', at), s.size());
    std::string line = s.substr(at, end - at);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    if (line.size() > kMaxParserLineHead + kMaxParserLineTail + 3)
      line = line.substr(0, kMaxParserLineHead) + "..." + line.substr(line.size() - kMaxParserLineTail);
    if (!line.empty()) out += (out.empty() ? "" : ";") + line;
    at = end + 1;
  }
  return out;
}

// The glTF file's bytes. Only a regular file of at most kMaxFileBytes is opened: a FIFO would
// block, /dev/zero would never end, and stat tells both before anything is read.
StatusOr<std::vector<unsigned char>> read_input(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) return Status(StatusCode::kNotFound, path + ": no such file");
    return io_error(path + ": cannot be examined: " + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) return io_error(path + ": is a directory, not a glTF file");
  if (!S_ISREG(st.st_mode)) return file_error(path, "is " + file_kind(st.st_mode) + ", not a regular file: Untangle reads glTF files");
  const std::string limit = std::to_string(kMaxFileBytes >> 20) + " MB";
  if (static_cast<uint64_t>(st.st_size) > kMaxFileBytes)
    return file_error(path, "is " + std::to_string(st.st_size >> 20) + " MB, more than the " + limit + " Untangle reads");
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return io_error(path + ": cannot be opened for reading: " + std::strerror(errno));
  struct stat opened {};
  if (::fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode) || opened.st_size != st.st_size) {
    ::close(fd);
    return io_error(path + ": changed while it was being opened");
  }
  // Read to the end, not to the size stat gave: a /proc file says 0 bytes and has more.
  std::vector<unsigned char> bytes;
  int read_errno = 0;
  try {
    bytes.resize(static_cast<size_t>(st.st_size) + 1);
    size_t done = 0;
    for (;;) {
      if (done == bytes.size()) {
        if (done > kMaxFileBytes) break;
        bytes.resize(std::min<uint64_t>(2 * done + 4096, kMaxFileBytes + 1));
      }
      const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) read_errno = errno;
      if (n <= 0) break;
      done += static_cast<size_t>(n);
    }
    bytes.resize(done);
  } catch (const std::bad_alloc&) {
    ::close(fd);
    return io_error(path + ": not enough memory to read its " + std::to_string(st.st_size >> 20) + " MB");
  }
  ::close(fd);
  if (read_errno != 0) return io_error(path + ": reading failed: " + std::strerror(read_errno));
  if (bytes.size() > kMaxFileBytes) return file_error(path, "grew past the " + limit + " Untangle reads while it was read");
  if (bytes.size() != static_cast<size_t>(st.st_size))
    return file_error(path, "is no ordinary file: its size says " + std::to_string(st.st_size) + " bytes, reading gave " +
                                std::to_string(bytes.size()) + " (a /proc or /sys file, or a file being written)");
  if (bytes.empty()) return file_error(path, "empty file, not glTF");
  return bytes;
}

// What glTF 2.0 says each top-level member is. tinygltf skips a member of another kind without a
// word ("animations": {} reads as no animations), so the text is judged instead.
struct TopLevelKind {
  const char* key;
  char first;  // '[' array, '{' object, '0' integer
};
constexpr TopLevelKind kTopLevelKinds[] = {
    {"accessors", '['}, {"animations", '['}, {"asset", '{'},  {"buffers", '['},    {"bufferViews", '['},
    {"cameras", '['},   {"extensions", '{'}, {"extensionsRequired", '['}, {"extensionsUsed", '['}, {"extras", '{'},
    {"images", '['},    {"materials", '['},  {"meshes", '['}, {"nodes", '['},      {"samplers", '['},
    {"scene", '0'},     {"scenes", '['},     {"skins", '['},  {"textures", '['}};

std::string kind_name(char first) {
  if (first == '[') return "an array";
  if (first == '{') return "an object";
  if (first == '"') return "a string";
  if (first == 'n') return "null";
  if (first == 't' || first == 'f') return "a boolean";
  return "a number";
}

// The JSON text (text[0, size)) before the parser sees it: nesting too deep for it, top-level
// members of the wrong kind, and a skin past the joint limit (parsing 100,000 nodes takes seconds).
Status check_json_text(const char* text, size_t size, int max_joints, const std::string& path) {
  const JsonScan scan = scan_json(text, size, kMaxJsonDepth);
  if (scan.largest_skin_joints > static_cast<size_t>(max_joints)) return too_many_joints(path, scan.largest_skin_joints, max_joints);
  if (scan.too_deep)
    return file_error(path, "its JSON nests arrays and objects more than " + std::to_string(kMaxJsonDepth) +
                                " levels deep (at byte " + std::to_string(scan.too_deep_at) +
                                (scan.too_deep_in.empty() ? "" : ", in '" + scan.too_deep_in + "'") +
                                "); Untangle reads at most " + std::to_string(kMaxJsonDepth));
  for (const JsonTopMember& member : scan.top_members)
    for (const TopLevelKind& kind : kTopLevelKinds) {
      if (member.key != kind.key) continue;
      const bool integer = std::isdigit(static_cast<unsigned char>(member.first)) != 0;
      if (kind.first == '0' ? integer : member.first == kind.first) continue;
      return file_error(path, "its top-level '" + member.key + "' is " + kind_name(member.first) +
                                  ", where glTF 2.0 wants " + (kind.first == '0' ? "a scene index" : kind_name(kind.first)));
    }
  return Status::ok();
}

}  // namespace

StatusOr<std::shared_ptr<Document>> read_document(const std::string& path, int max_joints) {
  auto bytes_or = read_input(path);
  if (!bytes_or.is_ok()) return bytes_or.status();
  const std::vector<unsigned char>& bytes = *bytes_or;

  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (binary) {
    const Status s = check_glb(bytes, path);
    if (!s.is_ok()) return s;
    if (Status d = check_json_text(reinterpret_cast<const char*>(bytes.data()) + 20, read_u32(bytes, 12), max_joints, path);
        !d.is_ok())
      return d;
  } else {
    size_t i = 0;
    while (i < bytes.size() && std::isspace(bytes[i])) ++i;
    if (i == bytes.size() || bytes[i] != '{') return file_error(path, "not a glTF file (neither glb nor glTF JSON)");
    if (Status d = check_json_text(reinterpret_cast<const char*>(bytes.data()), bytes.size(), max_joints, path);
        !d.is_ok())
      return d;
  }

  auto doc = std::make_shared<Document>();
  doc->path = path;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&keep_encoded_image, nullptr);
  // Extras as written, beside tinygltf's Values, which drop null, [] and {} (extras_json.cc).
  loader.SetStoreOriginalJSONForExtrasAndExtensions(true);
  std::error_code ec;
  const fs::path folder = fs::absolute(path, ec).parent_path();
  ExternalFiles files;
  files.canonical_base = fs::canonical(folder, ec);
  if (ec) return io_error(path + ": its folder cannot be resolved: " + ec.message());
  const std::string base_dir = folder.string();
  files.base_prefix = base_dir.empty() || base_dir.back() != '/' ? base_dir + "/" : base_dir;
  loader.SetFsCallbacks({&external_file_exists, &keep_path, &read_external_file, &refuse_writing, &files});
  std::string err, warn;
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
  if (!files.refusal.empty()) return file_error(path, files.refusal);
  if (!ok) return file_error(path, "not a valid glTF file: " + trim(err.empty() ? warn : err));
  if (!warn.empty()) doc->notes.push_back("glTF parser: " + trim(warn));
  return doc;
}

}  // namespace untangle::io

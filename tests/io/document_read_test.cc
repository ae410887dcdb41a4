// read_document on hostile files: external URIs that would read outside the glTF file's folder, or
// from something that is not a regular file, are refused quickly with the file and the URI named;
// so are inputs that are no regular file, too large, or nested too deep for the parser.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>

#include "glb_edit.h"
#include "io/character.h"

namespace untangle::io {
namespace {

namespace fs = std::filesystem;
using test::bench;
using test::GltfParts;

// A refusal is a check, not a read: far below this even on a loaded machine.
constexpr double kQuickSeconds = 2.0;
// A load that blocks (on a FIFO) is killed by SIGALRM after this, failing the test binary
// instead of hanging it.
constexpr unsigned kHangSeconds = 20;

class DocumentRead : public ::testing::Test {
 protected:
  // Loads `path` under an alarm; expects exit-2 input that names the file and `uri`, in time.
  void expect_refused(const std::string& path, const std::string& uri, const std::string& why) {
    const auto start = std::chrono::steady_clock::now();
    ::alarm(kHangSeconds);
    auto c = load_character(path);
    ::alarm(0);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_FALSE(c.is_ok()) << path << " with URI '" << uri << "' loaded";
    EXPECT_EQ(c.status().code(), StatusCode::kInvalidInput) << c.status().message();
    const std::string& m = c.status().message();
    EXPECT_EQ(m.rfind(path, 0), 0u) << "message must start with the path: " << m;
    EXPECT_NE(m.find("'" + uri + "'"), std::string::npos) << "the URI is not named: " << m;
    EXPECT_NE(m.find(why), std::string::npos) << "'" << why << "' not in: " << m;
    EXPECT_LT(seconds, kQuickSeconds) << m;
  }

  // The rig as .gltf whose buffer 0 has `uri` (and the right byteLength), no .bin written.
  std::string gltf_with_buffer_uri(const std::string& uri) {
    nlohmann::json j = rig_.json;
    j["buffers"] = nlohmann::json::array({{{"byteLength", rig_.bin.size()}, {"uri", uri}}});
    const std::string text = j.dump();
    const std::string path = tmp_.path + "/hostile.gltf";
    test::write_bytes(path, std::vector<uint8_t>(text.begin(), text.end()));
    return path;
  }

  const test::TempDir tmp_{"document"};
  const GltfParts rig_ = GltfParts::read_glb(bench("rig.glb"));
};

TEST_F(DocumentRead, BufferUriLeavingTheFolderIsRefused) {
  expect_refused(gltf_with_buffer_uri("../../etc/passwd"), "../../etc/passwd", "'..'");
  // Going down first does not earn a way further up.
  expect_refused(gltf_with_buffer_uri("a/../../x.bin"), "a/../../x.bin", "'..'");
  // tinygltf percent-decodes URIs before opening them: the decoded path is what is checked.
  expect_refused(gltf_with_buffer_uri("%2e%2e/%2e%2e/etc/passwd"), "../../etc/passwd", "'..'");
}

TEST_F(DocumentRead, AbsoluteBufferPathIsRefused) {
  // The bench rig's own bytes at an absolute path would load if absolute paths were followed.
  rig_.write_gltf_external(tmp_.path + "/source.gltf", "rig.bin");
  const std::string absolute = fs::absolute(tmp_.path + "/rig.bin").string();
  expect_refused(gltf_with_buffer_uri(absolute), absolute, "absolute path");
  expect_refused(gltf_with_buffer_uri("/etc/passwd"), "/etc/passwd", "absolute path");
}

TEST_F(DocumentRead, SchemesOtherThanDataAreRefused) {
  expect_refused(gltf_with_buffer_uri("file:///etc/passwd"), "file:///etc/passwd", "'file:' URI");
  expect_refused(gltf_with_buffer_uri("https://example.com/rig.bin"), "https://example.com/rig.bin", "'https:' URI");
  // A data URI of a type tinygltf does not decode is not a file name either.
  expect_refused(gltf_with_buffer_uri("data:application/json;base64,AAAA"), "data:application/json;base64,AAAA",
                 "not base64 data of a type glTF uses");
}

TEST_F(DocumentRead, FifoAsBufferIsRefusedWithoutBlocking) {
  const std::string fifo = tmp_.path + "/pipe.bin";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Nobody ever writes to it: opening it for reading would wait forever.
  expect_refused(gltf_with_buffer_uri("pipe.bin"), "pipe.bin", "a FIFO");
}

TEST_F(DocumentRead, DirectoryOrDeviceAsBufferIsRefused) {
  fs::create_directories(tmp_.path + "/folder.bin");
  expect_refused(gltf_with_buffer_uri("folder.bin"), "folder.bin", "a directory");
  // A link inside the folder to a device: the link's words are harmless, its target is not.
  fs::create_symlink("/dev/zero", tmp_.path + "/zero.bin");
  expect_refused(gltf_with_buffer_uri("zero.bin"), "zero.bin", "a character device");
}

TEST_F(DocumentRead, SymbolicLinkOutOfTheFolderIsRefused) {
  // The link's target is the rig's real buffer: only the link's way out of the folder is wrong.
  const test::TempDir elsewhere("document-elsewhere");
  rig_.write_gltf_external(elsewhere.path + "/source.gltf", "rig.bin");
  fs::create_symlink(elsewhere.path + "/rig.bin", tmp_.path + "/linked.bin");
  expect_refused(gltf_with_buffer_uri("linked.bin"), "linked.bin", "symbolic link");
}

TEST_F(DocumentRead, ImageUriLeavingTheFolderIsRefused) {
  // tinygltf reads external images too (and only warns when it cannot): the same rules hold.
  GltfParts parts = rig_;
  parts.json["images"] = {{{"uri", "../../etc/passwd"}}};
  parts.json["textures"] = {{{"source", 0}}};
  const std::string path = tmp_.path + "/image.gltf";
  parts.write_gltf_embedded(path);
  expect_refused(path, "../../etc/passwd", "'..'");
}

TEST_F(DocumentRead, ExternalFilesInsideTheFolderStillLoad) {
  // Next to the .gltf, and in a subfolder named through a harmless "..".
  rig_.write_gltf_external(tmp_.path + "/beside.gltf", "beside.bin");
  const io::Character beside = test::load_ok(tmp_.path + "/beside.gltf");
  EXPECT_EQ(beside.skeleton.joint_count(), 22);
  fs::create_directories(tmp_.path + "/buffers");
  fs::copy_file(tmp_.path + "/beside.bin", tmp_.path + "/buffers/rig.bin");
  const io::Character below = test::load_ok(gltf_with_buffer_uri("buffers/../buffers/rig.bin"));
  EXPECT_EQ(below.skin.positions.size(), beside.skin.positions.size());
  // A link that stays inside the folder is fine.
  fs::create_symlink("buffers/rig.bin", tmp_.path + "/inside_link.bin");
  EXPECT_EQ(test::load_ok(gltf_with_buffer_uri("inside_link.bin")).skeleton.joint_count(), 22);
}

TEST_F(DocumentRead, FileInTheWorkingDirectoryIsNotFound) {
  // tinygltf's fallback looks for a URI in the working directory too; a glTF elsewhere must not
  // reach it. The buffer exists only in the working directory (the project root, for the tests).
  const std::string name = ".document_read_test_" + std::to_string(::getpid()) + ".bin";
  test::write_bytes(name, rig_.bin);
  auto c = load_character(gltf_with_buffer_uri(name));
  fs::remove(name);
  ASSERT_FALSE(c.is_ok());
  EXPECT_NE(c.status().message().find(name), std::string::npos) << c.status().message();
}

TEST_F(DocumentRead, DataUriOfTheWrongSizeIsRefusedBriefly) {
  // tinygltf compares the decoded bytes with byteLength; its message quotes the whole URI, which
  // must not turn a large file into a message of its size.
  nlohmann::json j = rig_.json;
  j["buffers"] = nlohmann::json::array(
      {{{"byteLength", rig_.bin.size() + 4}, {"uri", "data:application/octet-stream;base64," + test::base64(rig_.bin)}}});
  const std::string text = j.dump();
  const std::string path = tmp_.path + "/short.gltf";
  test::write_bytes(path, std::vector<uint8_t>(text.begin(), text.end()));
  auto c = load_character(path);
  ASSERT_FALSE(c.is_ok());
  EXPECT_EQ(c.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(c.status().message().find("Buffer"), std::string::npos) << c.status().message().substr(0, 400);
  EXPECT_LT(c.status().message().size(), 1000u) << "the data URI is " << rig_.bin.size() * 4 / 3 << " characters";
}

// Loads `path` under the alarm; expects a refusal (any code: each is exit 2) that starts with the
// path and holds `words`, within kQuickSeconds.
void expect_input_refused(const std::string& path, const std::vector<std::string>& words) {
  const auto start = std::chrono::steady_clock::now();
  ::alarm(kHangSeconds);
  auto c = load_character(path);
  ::alarm(0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_FALSE(c.is_ok()) << path << " loaded";
  const std::string& m = c.status().message();
  EXPECT_NE(c.status().code(), StatusCode::kSolverFailed) << m;
  EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << "message must start with the path: " << m;
  for (const std::string& w : words) EXPECT_NE(m.find(w), std::string::npos) << "'" << w << "' not in: " << m;
  EXPECT_LT(seconds, kQuickSeconds) << m;
}

TEST_F(DocumentRead, InputThatIsNoRegularFileIsRefused) {
  const std::string fifo = tmp_.path + "/pose.glb";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_input_refused(fifo, {"a FIFO", "not a regular file"});
  expect_input_refused("/dev/zero", {"a character device", "not a regular file"});
  // A regular file by stat, 0 bytes by its size, and no bytes that can be read at offset 0.
  expect_input_refused("/proc/self/mem", {"reading failed"});
  // Regular by stat with a size of 0, yet full of text: a pseudo-file, not a glTF file.
  expect_input_refused("/proc/self/status", {"its size says 0 bytes"});
  expect_input_refused(tmp_.path, {"is a directory"});
}

TEST_F(DocumentRead, InputOverTheSizeLimitIsRefusedBeforeReading) {
  // A sparse file: 513 MB by stat, no disk, and a glb header so only its size is wrong.
  const std::string path = tmp_.path + "/huge.glb";
  const std::vector<uint8_t> header = test::read_bytes(bench("rig.glb"));
  test::write_bytes(path, std::vector<uint8_t>(header.begin(), header.begin() + 20));
  ASSERT_EQ(::truncate(path.c_str(), off_t(513) << 20), 0);
  expect_input_refused(path, {"513 MB", "more than the 512 MB"});
}

// The rig's JSON with `nested` spliced in as node 1's extras.depth_probe.
std::string rig_text_with_extras(const GltfParts& rig, const std::string& nested) {
  nlohmann::json j = rig.json;
  j["nodes"][1]["extras"]["depth_probe"] = "@PROBE@";
  std::string text = j.dump();
  text.replace(text.find("\"@PROBE@\""), 9, nested);
  return text;
}

void put_u32(std::vector<uint8_t>& out, uint32_t v) {
  const auto* p = reinterpret_cast<const uint8_t*>(&v);
  out.insert(out.end(), p, p + 4);
}

// A glb of JSON text as given (GltfParts would parse and re-dump it) and one BIN chunk.
void write_glb_text(const std::string& path, std::string json, std::vector<uint8_t> bin) {
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin.push_back(0);
  std::vector<uint8_t> out = {'g', 'l', 'T', 'F'};
  put_u32(out, 2);
  put_u32(out, static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  put_u32(out, static_cast<uint32_t>(json.size()));
  put_u32(out, 0x4E4F534A);  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  put_u32(out, static_cast<uint32_t>(bin.size()));
  put_u32(out, 0x004E4942);  // "BIN"
  out.insert(out.end(), bin.begin(), bin.end());
  test::write_bytes(path, out);
}

std::string nested_arrays(int levels) { return std::string(levels, '[') + std::string(levels, ']'); }

TEST_F(DocumentRead, DeeplyNestedExtrasAreRefusedBeforeParsing) {
  // 15,000 levels: tinygltf turns extras into values recursively, which this would take the stack.
  constexpr int kLevels = 15000;
  const std::string gltf = tmp_.path + "/deep.gltf";
  rig_.write_gltf_embedded(gltf);
  GltfParts embedded;  // the embedded .gltf's JSON, buffer and all, with the probe spliced in
  embedded.json = nlohmann::json::parse(test::read_text(gltf));
  const std::string text = rig_text_with_extras(embedded, nested_arrays(kLevels));
  test::write_bytes(gltf, std::vector<uint8_t>(text.begin(), text.end()));
  expect_input_refused(gltf, {"more than 64 levels deep", "in 'nodes'", "at most 64"});
  // The same in a glb's JSON chunk, as objects, in the top-level extensions.
  std::string objects;
  for (int i = 0; i < kLevels; ++i) objects += "{\"a\":";
  objects += "0" + std::string(kLevels, '}');
  nlohmann::json j = rig_.json;
  j["buffers"] = nlohmann::json::array({{{"byteLength", rig_.bin.size()}}});
  j["extensions"] = {{"EXT_probe", "@PROBE@"}};
  std::string glb_json = j.dump();
  glb_json.replace(glb_json.find("\"@PROBE@\""), 9, objects);
  const std::string glb = tmp_.path + "/deep.glb";
  write_glb_text(glb, glb_json, rig_.bin);
  expect_input_refused(glb, {"more than 64 levels deep", "in 'extensions'"});
}

TEST_F(DocumentRead, ModestNestingAndBracketsInStringsStillLoad) {
  // Extras 40 levels deep (45 with the glTF structure around them) are legitimate.
  const std::string text = rig_text_with_extras(rig_, nested_arrays(40));
  nlohmann::json j = nlohmann::json::parse(text);
  GltfParts parts = rig_;
  parts.json = j;
  // Brackets inside a string are text, however many.
  parts.json["nodes"][2]["extras"]["note"] = std::string(20000, '[') + "\"{";
  parts.write_glb(tmp_.path + "/modest.glb");
  EXPECT_EQ(test::load_ok(tmp_.path + "/modest.glb").skeleton.joint_count(), 22);
}

}  // namespace
}  // namespace untangle::io

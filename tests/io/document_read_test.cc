// read_document on hostile files: external URIs that would read outside the glTF file's folder, or
// from something that is not a regular file, are refused quickly with the file and the URI named.
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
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

}  // namespace
}  // namespace untangle::io

// Hostile and broken input through the built untangle-cli: exit 2 with a sentence naming the file
// and the problem, never a hang, a crash or a file read from elsewhere.
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>

#include "cli/cli_runner.h"
#include "io/glb_edit.h"

namespace untangle::test {
namespace {

// `timeout` ends a hanging run with exit 124 instead of hanging the test binary.
constexpr int kTimeoutSeconds = 30;

CliRun run_bounded(const std::string& arguments) {
  return run_cli_via("timeout " + std::to_string(kTimeoutSeconds), arguments);
}

// The rig as .gltf in `dir` whose buffer is the URI `uri`.
std::string rig_with_buffer_uri(const std::string& dir, const std::string& uri) {
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  nlohmann::json j = parts.json;
  j["buffers"] = nlohmann::json::array({{{"byteLength", parts.bin.size()}, {"uri", uri}}});
  const std::string text = j.dump(), path = dir + "/hostile.gltf";
  write_bytes(path, std::vector<uint8_t>(text.begin(), text.end()));
  return path;
}

TEST(HostileInput, ExternalUrisOutsideTheFolderAreExit2) {
  const TempDir dir("hostile-uri");
  ASSERT_EQ(::mkfifo((dir.path + "/pipe.bin").c_str(), 0600), 0);
  for (const std::string uri : {"../../etc/passwd", "/etc/passwd", "file:///etc/passwd", "pipe.bin"}) {
    const std::string path = rig_with_buffer_uri(dir.path, uri);
    const CliRun run = run_bounded("info " + path);
    EXPECT_EQ(run.exit_code, 2) << uri << ": " << run.err;
    EXPECT_EQ(run.err.rfind("untangle-cli: " + path + ": ", 0), 0u) << run.err;
    EXPECT_NE(run.err.find("'" + uri + "'"), std::string::npos) << run.err;
  }
}

TEST(HostileInput, InputsThatAreNoGltfFileAreExit2) {
  // Each would block, never end, crash the parser (15,000 nested arrays in extras) or abort
  // (exit 134) without its check.
  const TempDir dir("hostile-input");
  const std::string fifo = dir.path + "/pose.glb";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  parts.json["nodes"][3]["extras"] = {{"probe", "@PROBE@"}};
  std::string text = parts.json.dump();
  text.replace(text.find("\"@PROBE@\""), 9, std::string(15000, '[') + std::string(15000, ']'));
  nlohmann::json j = nlohmann::json::parse(text);
  const std::string deep = dir.path + "/deep.glb";
  parts.json = j;
  parts.write_glb(deep);
  const std::string huge = dir.path + "/huge.glb";
  write_bytes(huge, {'g', 'l', 'T', 'F'});
  ASSERT_EQ(::truncate(huge.c_str(), off_t(600) << 20), 0);
  const std::pair<std::string, std::string> cases[] = {{fifo, "FIFO"},
                                                       {"/dev/zero", "character device"},
                                                       {"/proc/self/mem", "reading failed"},
                                                       {dir.path, "directory"},
                                                       {deep, "more than 64 levels deep"},
                                                       {huge, "more than the 512 MB"}};
  for (const auto& [path, words] : cases) {
    const CliRun run = run_bounded("info " + path);
    EXPECT_EQ(run.exit_code, 2) << path << ": " << run.err;
    EXPECT_EQ(run.err.rfind("untangle-cli: " + path + ": ", 0), 0u) << run.err;
    EXPECT_NE(run.err.find(words), std::string::npos) << run.err;
  }
}

}  // namespace
}  // namespace untangle::test

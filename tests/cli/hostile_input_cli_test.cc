// Hostile and broken input through the built untangle-cli: exit 2 with a sentence naming the file
// and the problem, never a hang, a crash or a file read from elsewhere.
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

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
  parts.json["buffers"] = nlohmann::json::array({{{"byteLength", parts.bin.size()}}});
  std::string text = parts.json.dump();
  text.replace(text.find("\"@PROBE@\""), 9, std::string(15000, '[') + std::string(15000, ']'));
  // Written as text: parsing it back here would take the test's own stack (under ASan it does).
  const std::string deep = dir.path + "/deep.glb";
  write_glb_json_text(deep, text, parts.bin);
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

TEST(HostileInput, FieldsOfTheWrongShapeAreExit2) {
  // Each loaded before, quietly wrong: no limits on the spine, a spine scaled by 1/3, no animations.
  const TempDir dir("hostile-fields");
  const std::pair<std::function<void(GltfParts&)>, std::vector<std::string>> cases[] = {
      {[](GltfParts& p) { p.json["nodes"][p.node("Spine")]["extras"]["limits_deg"] = nlohmann::json::array(); },
       {"'Spine'", "extras.limits_deg"}},
      {[](GltfParts& p) { p.json["nodes"][p.node("Spine")]["scale"] = {-1.0, 1.0, 1.0}; }, {"'Spine'", "negative scale"}},
      {[](GltfParts& p) { p.json["animations"] = nlohmann::json::object(); }, {"'animations' is an object"}}};
  for (const auto& [edit, words] : cases) {
    GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
    edit(parts);
    const std::string path = dir.path + "/variant.glb";
    parts.write_glb(path);
    const CliRun run = run_cli("info " + path);
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_EQ(run.err.rfind("untangle-cli: " + path + ": ", 0), 0u) << run.err;
    for (const std::string& w : words) EXPECT_NE(run.err.find(w), std::string::npos) << run.err;
  }
}

TEST(StrictOptions, NumbersOutsideTheirRangeOrNotPlainAreExit2) {
  // Refused while reading the words: nothing is loaded, nothing written.
  const TempDir dir("strict-options");
  const std::string head = "unfold " + bench("unfold/pose_000.glb") + " -o " + dir.path + "/m.glb ";
  const std::pair<std::string, std::string> bad[] = {
      {"--fps 0", "[1, 240]"},         {"--fps 241", "[1, 240]"},        {"--fps inf", "[1, 240]"},
      {"--fps nan", "[1, 240]"},       {"--fps 1e12", "[1, 240]"},       {"--fps 0x1E", "[1, 240]"},
      {"--fps ' 30'", "[1, 240]"},     {"--fps 30fps", "[1, 240]"},      {"--speed 0.001", "[0.01, 100]"},
      {"--speed 101", "[0.01, 100]"},  {"--speed -1.5", "[0.01, 100]"},  {"--speed 1e400", "[0.01, 100]"},
      {"--max-steps 0", "[1, 1000000]"},      {"--max-steps 0.5", "[1, 1000000]"},
      {"--max-steps 1e12", "[1, 1000000]"},   {"--max-steps 1000001", "[1, 1000000]"},
      {"--max-steps inf", "[1, 1000000]"},    {"--max-steps 99999999999999999999", "[1, 1000000]"},
      {"--max-steps 10.0", "[1, 1000000]"},   {"--max-steps -3", "[1, 1000000]"}};
  for (const auto& [option, range] : bad) {
    const CliRun run = run_cli(head + option);
    EXPECT_EQ(run.exit_code, 2) << option << ": " << run.err;
    const std::string name = option.substr(0, option.find(' '));
    EXPECT_EQ(run.err.rfind("untangle-cli: " + name + " takes ", 0), 0u) << option << ": " << run.err;
    EXPECT_NE(run.err.find(range), std::string::npos) << option << ": " << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path + "/m.glb")) << option;
  }
  // The ends of each range, and plain notations, are taken.
  // (The slowest speed at the lowest rate keeps the written motion short.)
  for (const std::string good : {"--fps 1 --speed 0.01 --max-steps 1", "--fps 240 --speed 100 --max-steps 1000000",
                                 "--fps 2.5e1 --speed +1.5 --max-steps +20"}) {
    const CliRun run = run_cli(head + good + " --json");
    EXPECT_NE(run.exit_code, 2) << good << ": " << run.err;
  }
}

TEST(StrictOptions, RepeatedPinIsOnePin) {
  // The same joint pinned four times writes exactly the motion of one pin (a repeated constraint
  // row changed the solver's rounding, and so the bytes, before).
  const TempDir dir("pins");
  const std::string pose = bench("unfold/pose_003.glb");
  const CliRun once = run_cli("unfold " + pose + " -o " + dir.path + "/once.glb --pin LeftFoot --json");
  ASSERT_EQ(once.exit_code, 0) << once.err;
  const CliRun four = run_cli("unfold " + pose + " -o " + dir.path + "/four.glb --pin LeftFoot --pin LeftFoot " +
                              "--pin LeftFoot --pin LeftFoot --json");
  ASSERT_EQ(four.exit_code, 0) << four.err;
  EXPECT_EQ(read_bytes(dir.path + "/once.glb"), read_bytes(dir.path + "/four.glb"));
  EXPECT_EQ(once.summary["steps"], four.summary["steps"]);
  // Two different joints stay two pins.
  const CliRun two = run_cli("unfold " + pose + " -o " + dir.path + "/two.glb --pin LeftFoot --pin RightFoot --json");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_NE(read_bytes(dir.path + "/once.glb"), read_bytes(dir.path + "/two.glb"));
}

}  // namespace
}  // namespace untangle::test

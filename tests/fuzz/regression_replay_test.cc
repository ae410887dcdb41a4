// Every file of tests/fuzz/regressions, replayed through the fuzzer's own entry (load_path_entry.h)
// in the ordinary build: each must keep the harness's rules, and the file's name says what it must
// do beyond that (regressions/README.md): "uri_*", "image_uri_*", "json_*", "glb_*" and "not_*"
// files are refused naming their file; "*_ok.*" files load.
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "load_path_entry.h"

namespace untangle::fuzz {
namespace {

namespace fs = std::filesystem;

// A load that blocks (a FIFO opened) is killed by SIGALRM after this, failing the binary instead of
// hanging it; far beyond any load of these small files.
constexpr unsigned kHangSeconds = 30;

std::vector<uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

LoadPathOutcome replay(const std::vector<uint8_t>& bytes) {
  ::alarm(kHangSeconds);
  LoadPathOutcome outcome = run_load_path(bytes.data(), bytes.size());
  ::alarm(0);
  return outcome;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

bool must_be_refused(const std::string& name) {
  return starts_with(name, "uri_") || starts_with(name, "image_uri_") || starts_with(name, "json_") ||
         (starts_with(name, "glb_") && name.find("_ok.") == std::string::npos) || starts_with(name, "not_") ||
         starts_with(name, "empty_input");
}

std::vector<fs::path> regression_files() {
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(UNTANGLE_FUZZ_REGRESSIONS))
    if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FuzzRegressions, EveryFileKeepsTheRulesAndDoesWhatItsNameSays) {
  const std::vector<fs::path> files = regression_files();
  ASSERT_FALSE(files.empty()) << "no regression files in " << UNTANGLE_FUZZ_REGRESSIONS;
  int loaded = 0, refused = 0;
  for (const fs::path& file : files) {
    const std::string name = file.filename().string();
    const LoadPathOutcome outcome = replay(read_bytes(file));
    EXPECT_EQ(outcome.violation, "") << name;
    if (must_be_refused(name)) EXPECT_FALSE(outcome.loaded) << name << " must be refused";
    if (name.find("_ok.") != std::string::npos) EXPECT_TRUE(outcome.loaded) << name << ": " << outcome.refusal;
    (outcome.loaded ? loaded : refused) += 1;
  }
  // Both sides reached: a harness that refused everything (or took everything) would test nothing.
  EXPECT_GT(loaded, 0);
  EXPECT_GT(refused, 0);
}

// The URI classes of issue 11 are refused with the URI named, not merely failed somewhere later.
TEST(FuzzRegressions, EscapingUrisAreRefusedNamingTheUri) {
  for (const char* name : {"uri_dotdot_canary.gltf", "uri_absolute.gltf", "uri_file_scheme.gltf", "uri_fifo.gltf",
                           "uri_directory.gltf", "uri_symlink_out.gltf", "image_uri_fifo.gltf"}) {
    const LoadPathOutcome outcome = replay(read_bytes(fs::path(UNTANGLE_FUZZ_REGRESSIONS) / name));
    EXPECT_FALSE(outcome.loaded) << name;
    EXPECT_NE(outcome.refusal.find("URI '"), std::string::npos) << name << ": " << outcome.refusal;
  }
}

// The template every reproducer was edited from is the default character's kind of file only in
// form: a match needs the same skeleton, so it must not match; a committed pose of the default
// character must.
TEST(FuzzRegressions, ThePoseMatchIsReachedByTheDefaultCharactersPoses) {
  const LoadPathOutcome chain = replay(read_bytes(fs::path(UNTANGLE_FUZZ_REGRESSIONS) / "chain_skinned_ok.gltf"));
  EXPECT_TRUE(chain.loaded) << chain.refusal;
  EXPECT_FALSE(chain.matched);
  const LoadPathOutcome pose = replay(read_bytes(fs::path(UNTANGLE_SOURCE_DIR) / "assets/poses/eagle.glb"));
  EXPECT_TRUE(pose.loaded) << pose.refusal;
  EXPECT_TRUE(pose.matched);
  EXPECT_EQ(pose.violation, "");
}

// The canary rule is not vacuous: a read of the file above the scratch folder during a load is seen.
TEST(FuzzHarness, ACanaryReadIsAViolation) {
  const std::vector<uint8_t> bytes = read_bytes(fs::path(UNTANGLE_FUZZ_REGRESSIONS) / "chain_skinned_ok.gltf");
  ASSERT_EQ(replay(bytes).violation, "");
  { std::ifstream canary(fs::path(scratch_folder()) / kCanaryUri); ASSERT_TRUE(canary.good()); }
  EXPECT_NE(replay(bytes).violation.find("canary"), std::string::npos);
  EXPECT_EQ(replay(bytes).violation, "") << "the canary's events must be drained by the load that saw them";
}

}  // namespace
}  // namespace untangle::fuzz

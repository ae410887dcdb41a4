// Writing where it cannot or must not: a missing folder, a device, a full disk (a file-size limit),
// a read-only folder, the input's own path, two writers at once. Each time the old file stays
// whole, no temporary file is left behind, and the sentence says what happened.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "cli/cli_runner.h"
#include "io/glb_edit.h"

namespace untangle::test {
namespace {

namespace fs = std::filesystem;

// The names in `dir` other than `keep`: a temporary file left behind shows here.
std::vector<std::string> others(const std::string& dir, const std::vector<std::string>& keep) {
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(keep.begin(), keep.end(), name) == keep.end()) left.push_back(name);
  }
  return left;
}

const std::string kOld = "the old motion";

struct Target {
  explicit Target(const std::string& tag) : dir(tag), path(dir.path + "/motion.glb") {
    write_bytes(path, std::vector<uint8_t>(kOld.begin(), kOld.end()));
  }
  TempDir dir;
  std::string path;
  void expect_untouched() const {
    EXPECT_EQ(read_text(path), kOld);
    EXPECT_EQ(others(dir.path, {"motion.glb"}), std::vector<std::string>{});
  }
};

std::string unfold_to(const std::string& out) { return "unfold " + bench("unfold/pose_000.glb") + " -o " + out; }

void expect_message(const CliRun& run, const std::string& out, const std::vector<std::string>& words) {
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(run.err.rfind("untangle-cli: " + out + ": ", 0), 0u) << run.err;
  for (const std::string& w : words) EXPECT_NE(run.err.find(w), std::string::npos) << w << " in: " << run.err;
}

TEST(OutputFaults, MissingFolderAndNonFilesAreRefusedBeforeWriting) {
  const TempDir dir("faults-folder");
  const std::string missing = dir.path + "/no/such/motion.glb";
  expect_message(run_cli(unfold_to(missing)), missing, {"its folder " + dir.path + "/no/such does not exist"});
  EXPECT_FALSE(fs::exists(dir.path + "/no"));
  // Renaming over a FIFO or a device would replace the node itself (root may do that to /dev/full;
  // tests/io/atomic_file_test.cc tries /dev/null, which the CLI's ".glb or .gltf" rule keeps out).
  const std::string fifo = dir.path + "/pipe.glb";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_message(run_cli(unfold_to(fifo)), fifo, {"is a FIFO", "left as it was"});
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  const std::string folder = dir.path + "/folder.glb";
  fs::create_directory(folder);
  expect_message(run_cli(unfold_to(folder)), folder, {"is a directory"});
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST(OutputFaults, FullDiskKeepsTheOldFile) {
  // A file-size limit of 8 KB (16 blocks of 512 bytes) fails the write partway, as a full disk does.
  const Target target("faults-full");
  expect_message(run_cli_via("ulimit -f 16;", unfold_to(target.path)), target.path,
                 {"writing failed", "file-size limit", "nothing was replaced"});
  target.expect_untouched();
}

TEST(OutputFaults, ReadOnlyFolderKeepsTheOldFile) {
  // Root writes through any file mode, so the folder is made read-only by a read-only bind mount
  // in a mount namespace of the run's own (unshare), which nothing outside the run sees.
  const Target target("faults-readonly");
  const std::string d = target.dir.path;
  if (std::system(("unshare -m sh -c 'mount --bind " + d + " " + d + " && mount -o remount,ro,bind " + d +
                   "' 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << "no mount namespace here (unshare -m needs CAP_SYS_ADMIN); a read-only folder cannot be made";
  const std::string wrapper = "unshare -m sh -c 'mount --bind " + d + " " + d + " && mount -o remount,ro,bind " + d +
                              " && exec \"$0\" \"$@\"'";
  expect_message(run_cli_via(wrapper, unfold_to(target.path)), target.path,
                 {"cannot create a temporary file beside it", "read-only file system", "nothing was replaced"});
  target.expect_untouched();
}

TEST(OutputFaults, OutputNamingTheInputIsRefused) {
  const TempDir dir("faults-self");
  const std::string pose = dir.path + "/pose.glb";
  fs::copy_file(bench("unfold/pose_000.glb"), pose);
  const std::vector<uint8_t> before = read_bytes(pose);
  expect_message(run_cli("unfold " + pose + " -o " + pose), pose, {"-o names the input", "left as it was"});
  // The same file by another name is the same file.
  expect_message(run_cli("interpolate " + pose + " " + bench("unfold/pose_001.glb") + " -o " + dir.path + "/./pose.glb"),
                 dir.path + "/./pose.glb", {"-o names the input"});
  EXPECT_EQ(read_bytes(pose), before);
  EXPECT_EQ(others(dir.path, {"pose.glb"}), std::vector<std::string>{});
}

TEST(OutputFaults, TwoWritersAtOnceLeaveOneWholeFile) {
  // Two unfolds of different poses into one file at the same time: the file ends as exactly one
  // of the two motions, never a mix, and neither leaves a temporary file.
  const TempDir dir("faults-two");
  const std::string a = bench("unfold/pose_000.glb"), b = bench("unfold/pose_003.glb");
  ASSERT_EQ(run_cli("unfold " + a + " -o " + dir.path + "/a.glb").exit_code, 0);
  ASSERT_EQ(run_cli("unfold " + b + " -o " + dir.path + "/b.glb").exit_code, 0);
  const std::string cli = UNTANGLE_CLI, out = dir.path + "/both.glb";
  for (int round = 0; round < 3; ++round) {
    const std::string command = "(" + cli + " unfold " + a + " -o " + out + " >/dev/null; echo $? > " + dir.path +
                                "/rc_a) & (" + cli + " unfold " + b + " -o " + out + " >/dev/null; echo $? > " +
                                dir.path + "/rc_b) & wait";
    ASSERT_EQ(std::system(command.c_str()), 0);
    EXPECT_EQ(read_text(dir.path + "/rc_a"), "0\n");
    EXPECT_EQ(read_text(dir.path + "/rc_b"), "0\n");
    const std::vector<uint8_t> got = read_bytes(out);
    EXPECT_TRUE(got == read_bytes(dir.path + "/a.glb") || got == read_bytes(dir.path + "/b.glb")) << round;
    EXPECT_EQ(others(dir.path, {"a.glb", "b.glb", "both.glb", "rc_a", "rc_b"}), std::vector<std::string>{});
  }
}

}  // namespace
}  // namespace untangle::test

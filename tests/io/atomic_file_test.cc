#include "io/atomic_file.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "glb_edit.h"

namespace untangle::io {
namespace {

namespace fs = std::filesystem;

size_t entries(const std::string& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFile, WritesAndReplaces) {
  // Flushed (the editor's saves) or renamed only (the CLI's outputs): the same file either way.
  for (const Durability durability : {Durability::kFlushed, Durability::kRenamed}) {
    SCOPED_TRACE(durability == Durability::kFlushed ? "flushed" : "renamed");
    const test::TempDir tmp("atomic");
    const std::string& dir = tmp.path;
    const std::string path = dir + "/out.bin";
    ASSERT_TRUE(write_file_atomically(path, "first", durability).is_ok());
    EXPECT_EQ(test::read_text(path), "first");
    ASSERT_TRUE(write_file_atomically(path, std::string("sec\0nd", 6), durability).is_ok());
    EXPECT_EQ(test::read_text(path), std::string("sec\0nd", 6));
    EXPECT_EQ(entries(dir), 1u) << "no temporary file may stay behind";
  }
}

TEST(AtomicFile, FailureLeavesTargetAndNoTemporary) {
  const test::TempDir tmp("atomic");
  const std::string& dir = tmp.path;
  // The target is a non-empty directory: the rename fails after the temporary file was written.
  const std::string target = dir + "/taken";
  fs::create_directories(target + "/inside");
  const Status s = write_file_atomically(target, "data");
  ASSERT_FALSE(s.is_ok());
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_NE(s.message().find(target), std::string::npos);
  EXPECT_TRUE(fs::is_directory(target + "/inside"));
  EXPECT_EQ(entries(dir), 1u) << "the temporary file must be removed";
  // A directory that does not exist.
  const Status missing = write_file_atomically(dir + "/no/such/dir/file.glb", "data");
  EXPECT_EQ(missing.code(), StatusCode::kIoError);
}

// How long the child sleeps halfway through its write: the parent signals it well within this.
constexpr int kPauseMs = 10000;
// How long the parent waits for the child's temporary file to appear.
constexpr double kAppearSeconds = 10.0;

bool has_temporary(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".tmp") return true;
  return false;
}

// Forks a child that replaces `target` with 1 MB (pausing halfway for `pause_ms`), waits for its
// temporary file, sends it `sig`, and returns the child's wait status.
int signal_mid_write(const std::string& dir, const std::string& target, int sig, int pause_ms, bool child_ignores) {
  const pid_t child = ::fork();
  if (child == 0) {
    if (child_ignores) ::signal(sig, SIG_IGN);
    pause_mid_write_for_testing(pause_ms);
    const Status s = write_file_atomically(target, std::string(1 << 20, 'n'));
    ::_exit(s.is_ok() ? 0 : 1);
  }
  const auto start = std::chrono::steady_clock::now();
  while (!has_temporary(dir) &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < kAppearSeconds)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_TRUE(has_temporary(dir)) << "the child's temporary file never appeared";
  ::kill(child, sig);
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

TEST(AtomicFile, StopSignalMidWriteRemovesTheTemporaryFile) {
  for (const int sig : {SIGTERM, SIGINT}) {
    SCOPED_TRACE(sig);
    const test::TempDir tmp("atomic-signal");
    const std::string target = tmp.path + "/motion.glb";
    ASSERT_TRUE(write_file_atomically(target, "old").is_ok());
    const auto start = std::chrono::steady_clock::now();
    const int status = signal_mid_write(tmp.path, target, sig, kPauseMs, false);
    // The signal still ends the process as it would have (its default action, raised again),
    // and at once: not after the pause.
    EXPECT_TRUE(WIFSIGNALED(status));
    if (WIFSIGNALED(status)) EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), kPauseMs / 2000.0);
    EXPECT_FALSE(has_temporary(tmp.path)) << "the temporary file was left behind";
    EXPECT_EQ(entries(tmp.path), 1u);
    EXPECT_EQ(test::read_text(target), "old") << "the old output must stay whole";
  }
}

TEST(AtomicFile, IgnoredSignalLetsTheWriteFinish) {
  // A process that ignores SIGTERM (nohup and the like) keeps ignoring it while it writes.
  const test::TempDir tmp("atomic-ignored");
  const std::string target = tmp.path + "/motion.glb";
  ASSERT_TRUE(write_file_atomically(target, "old").is_ok());
  const int status = signal_mid_write(tmp.path, target, SIGTERM, 300, true);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(entries(tmp.path), 1u);
  EXPECT_EQ(test::read_text(target), std::string(1 << 20, 'n'));
}

TEST(AtomicFile, HandlersAreOnlyThereWhileWriting) {
  // Outside a write, the process's own signal dispositions are untouched.
  const test::TempDir tmp("atomic-handlers");
  struct sigaction before {}, after {};
  ::sigaction(SIGTERM, nullptr, &before);
  ASSERT_TRUE(write_file_atomically(tmp.path + "/f", "x").is_ok());
  ::sigaction(SIGTERM, nullptr, &after);
  EXPECT_EQ(before.sa_handler, after.sa_handler);
}

TEST(AtomicFile, KilledWritersTemporaryIsRemovedByTheNextWrite) {
  // SIGKILL leaves no chance to clean up: the old file stays whole, the temporary file stays; the
  // next write to the same file removes it (its writer is gone), and leaves a live writer's alone.
  const test::TempDir tmp("atomic-killed");
  const std::string target = tmp.path + "/motion.glb";
  ASSERT_TRUE(write_file_atomically(target, "old").is_ok());
  const int status = signal_mid_write(tmp.path, target, SIGKILL, kPauseMs, false);
  EXPECT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(test::read_text(target), "old");
  EXPECT_TRUE(has_temporary(tmp.path));
  const std::string live = tmp.path + "/.motion.glb." + std::to_string(::getpid()) + ".999.tmp";
  test::write_bytes(live, {'x'});
  ASSERT_TRUE(write_file_atomically(target, "new").is_ok());
  EXPECT_EQ(test::read_text(target), "new");
  EXPECT_EQ(entries(tmp.path), 2u) << "the killed writer's temporary file must be gone";
  EXPECT_TRUE(fs::exists(live)) << "a live writer's temporary file must stay";
}

TEST(AtomicFile, TargetsThatAreNoRegularFileAreLeftAlone) {
  const test::TempDir tmp("atomic-kinds");
  const Status device = write_file_atomically("/dev/null", "data");
  EXPECT_EQ(device.code(), StatusCode::kIoError);
  EXPECT_NE(device.message().find("/dev/null: is a character device"), std::string::npos) << device.message();
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  const Status missing = write_file_atomically(tmp.path + "/none/f.glb", "data");
  EXPECT_NE(missing.message().find("its folder " + tmp.path + "/none does not exist"), std::string::npos)
      << missing.message();
}

}  // namespace
}  // namespace untangle::io

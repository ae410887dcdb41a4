#include "io/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "glb_edit.h"

namespace untangle::io {
namespace {

namespace fs = std::filesystem;

size_t entries(const std::string& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFile, WritesAndReplaces) {
  const test::TempDir tmp("atomic");
  const std::string& dir = tmp.path;
  const std::string path = dir + "/out.bin";
  ASSERT_TRUE(write_file_atomically(path, "first").is_ok());
  EXPECT_EQ(test::read_text(path), "first");
  ASSERT_TRUE(write_file_atomically(path, std::string("sec\0nd", 6)).is_ok());
  EXPECT_EQ(test::read_text(path), std::string("sec\0nd", 6));
  EXPECT_EQ(entries(dir), 1u) << "no temporary file may stay behind";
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

}  // namespace
}  // namespace untangle::io

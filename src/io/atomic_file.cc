#include "io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace untangle::io {

namespace {

namespace fs = std::filesystem;

std::string errno_text() { return std::strerror(errno); }

// Unique within the process (counter) and across processes (pid); O_EXCL guards the rest.
std::string temp_name(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::string name = "." + target.filename().string() + "." + std::to_string(::getpid()) + "." +
                           std::to_string(counter++) + ".tmp";
  return (target.parent_path() / name).string();
}

Status write_all(int fd, const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return io_error(errno_text());
    }
    done += static_cast<size_t>(n);
  }
  return Status::ok();
}

}  // namespace

Status write_file_atomically(const std::string& path, const std::string& bytes) {
  const fs::path target(path);
  if (target.filename().empty()) return io_error(path + ": not a file name");
  const std::string temp = temp_name(target);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return io_error(path + ": cannot create a temporary file beside it: " + errno_text());
  Status s = write_all(fd, bytes);
  // fsync before rename: otherwise a crash can leave the new name pointing at an empty file.
  if (s.is_ok() && ::fsync(fd) != 0) s = io_error(errno_text());
  if (::close(fd) != 0 && s.is_ok()) s = io_error(errno_text());
  if (s.is_ok()) {
    std::error_code ec;
    fs::rename(temp, target, ec);
    if (ec) s = io_error(ec.message());
  }
  if (!s.is_ok()) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    return io_error(path + ": writing failed: " + s.message());
  }
  return Status::ok();
}

}  // namespace untangle::io

#include "io/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace untangle::io {

namespace {

namespace fs = std::filesystem;

// What a failed system call means for the user, in words that say what to do about it.
std::string errno_text() {
  switch (errno) {
    case ENOSPC: return "no space left on the device (the disk is full)";
    case EDQUOT: return "the disk quota is used up";
    case EFBIG: return "the file would pass the file-size limit (ulimit -f)";
    case EROFS: return "the folder is on a read-only file system";
    case EACCES:
    case EPERM: return "permission denied (the folder is not writable)";
    default: return std::strerror(errno);
  }
}

// Unique within the process (counter) and across processes (pid); O_EXCL guards the rest.
std::string temp_name(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::string name = "." + target.filename().string() + "." + std::to_string(::getpid()) + "." +
                           std::to_string(counter++) + ".tmp";
  return (target.parent_path() / name).string();
}

// What would make writing `target` wrong before a byte is written: a folder that is not there, or
// a target that is not a regular file (renaming over /dev/full or a FIFO would replace the device
// node itself, and root may do that).
Status check_target(const fs::path& target, const std::string& path) {
  std::error_code ec;
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(folder, ec)) return io_error(path + ": its folder " + folder.string() + " does not exist");
  const fs::file_status st = fs::symlink_status(target, ec);
  if (ec || st.type() == fs::file_type::not_found || st.type() == fs::file_type::regular ||
      st.type() == fs::file_type::symlink)
    return Status::ok();
  const char* kind = st.type() == fs::file_type::directory   ? "a directory"
                     : st.type() == fs::file_type::character ? "a character device"
                     : st.type() == fs::file_type::block     ? "a block device"
                     : st.type() == fs::file_type::fifo      ? "a FIFO"
                                                             : "not a regular file";
  return io_error(path + ": is " + kind + "; Untangle replaces only regular files, and it is left as it was");
}

// A writer killed with SIGKILL (or by a power cut) cannot remove its temporary file: the next
// write to the same target removes those whose process is gone (".NAME.PID.N.tmp", temp_name).
// The folder is read with readdir and each name compared in place: a crowded folder (thousands of
// files) costs one pass of string compares, not a path object per entry.
void remove_stale_temporaries(const fs::path& target) {
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string prefix = "." + target.filename().string() + ".";
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return;
  std::vector<std::string> stale;
  while (const dirent* entry = ::readdir(dir)) {
    const char* name = entry->d_name;
    const size_t length = std::strlen(name);
    if (length <= prefix.size() + 4 || std::strncmp(name, prefix.c_str(), prefix.size()) != 0 ||
        std::strcmp(name + length - 4, ".tmp") != 0)
      continue;
    const long pid = std::strtol(name + prefix.size(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) stale.emplace_back(name);
  }
  ::closedir(dir);
  std::error_code ec;
  for (const std::string& name : stale) fs::remove(folder / name, ec);
}

// --- Removing the temporary file when the process is told to stop mid-write ---------------------
// A signal handler may neither allocate nor lock, so the temporary paths live in fixed slots,
// each published by an atomic flag; the handler unlinks every published path, puts back what the
// signal did before (the default: end the process) and raises it again.

// Writes at once: the editor's autosave and an export, the CLI's one output. A write that finds
// no free slot still happens, only unguarded.
constexpr int kTempSlots = 8;
// PATH_MAX on Linux; a longer temporary path is written unguarded too.
constexpr size_t kTempPathBytes = 4096;
// The signals that ask a process to stop and that a user sends: Ctrl+C, kill, a closed terminal.
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};
constexpr int kStopSignalCount = sizeof(kStopSignals) / sizeof(kStopSignals[0]);

struct TempSlot {
  std::atomic<bool> taken{false};      // owned by a write
  std::atomic<bool> published{false};  // `path` is complete and may be unlinked
  char path[kTempPathBytes] = {};  // initialised so that g_slots is zero-initialised data, not set up at start-up
};
TempSlot g_slots[kTempSlots];

// What each stop signal did before the first guarded write installed the handler; restored when
// the last one ends. `installed` is false for a signal that was ignored (it stops nothing).
struct sigaction g_previous[kStopSignalCount];
bool g_installed[kStopSignalCount];
std::mutex g_install_mutex;
int g_guarded_writes = 0;

static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler reads the slots' flags");

void on_stop_signal(int sig) {
  const int saved_errno = errno;
  for (TempSlot& slot : g_slots)
    if (slot.published.load(std::memory_order_acquire)) ::unlink(slot.path);
  for (int i = 0; i < kStopSignalCount; ++i)
    if (kStopSignals[i] == sig) ::sigaction(sig, &g_previous[i], nullptr);
  // Blocked while this handler runs: delivered, with the old action, as soon as it returns.
  ::raise(sig);
  errno = saved_errno;
}

// A file-size limit (ulimit -f) would end the process with SIGXFSZ halfway through the temporary
// file; ignored while writing, the write fails with EFBIG instead and is cleaned up and reported.
struct sigaction g_previous_xfsz;

void install_handlers() {
  std::lock_guard<std::mutex> lock(g_install_mutex);
  if (g_guarded_writes++ > 0) return;
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGXFSZ, &ignore, &g_previous_xfsz);
  struct sigaction action {};
  action.sa_handler = &on_stop_signal;
  action.sa_flags = SA_RESTART;
  sigemptyset(&action.sa_mask);
  for (const int sig : kStopSignals) sigaddset(&action.sa_mask, sig);  // one handler at a time
  for (int i = 0; i < kStopSignalCount; ++i) {
    ::sigaction(kStopSignals[i], nullptr, &g_previous[i]);
    g_installed[i] = g_previous[i].sa_handler != SIG_IGN;
    if (g_installed[i]) ::sigaction(kStopSignals[i], &action, nullptr);
  }
}

void restore_handlers() {
  std::lock_guard<std::mutex> lock(g_install_mutex);
  if (--g_guarded_writes > 0) return;
  ::sigaction(SIGXFSZ, &g_previous_xfsz, nullptr);
  for (int i = 0; i < kStopSignalCount; ++i)
    if (g_installed[i]) ::sigaction(kStopSignals[i], &g_previous[i], nullptr);
}

// Claims a slot for `path` for the lifetime of the guard; published before the file exists, so
// that no moment leaves a temporary file the handler does not know.
class TempGuard {
 public:
  explicit TempGuard(const std::string& path) {
    if (path.size() >= kTempPathBytes) return;
    for (TempSlot& slot : g_slots) {
      bool expected = false;
      if (!slot.taken.compare_exchange_strong(expected, true)) continue;
      std::memcpy(slot.path, path.c_str(), path.size() + 1);
      slot_ = &slot;
      break;
    }
    if (!slot_) return;
    install_handlers();
    slot_->published.store(true, std::memory_order_release);
  }
  ~TempGuard() {
    if (!slot_) return;
    slot_->published.store(false, std::memory_order_release);
    restore_handlers();
    slot_->taken.store(false, std::memory_order_release);
  }
  TempGuard(const TempGuard&) = delete;
  TempGuard& operator=(const TempGuard&) = delete;

 private:
  TempSlot* slot_ = nullptr;
};

std::atomic<int> g_pause_mid_write_ms{0};

Status write_all(int fd, const std::string& bytes) {
  size_t done = 0;
  const size_t half = bytes.size() / 2;
  while (done < bytes.size()) {
    const size_t chunk = done < half ? half - done : bytes.size() - done;
    const ssize_t n = ::write(fd, bytes.data() + done, chunk);
    if (n < 0) {
      if (errno == EINTR) continue;
      return io_error(errno_text());
    }
    done += static_cast<size_t>(n);
    if (done == half && g_pause_mid_write_ms.load() > 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(g_pause_mid_write_ms.load()));
  }
  return Status::ok();
}

}  // namespace

Status check_output_path(const std::string& path) {
  const fs::path target(path);
  if (target.filename().empty()) return io_error(path + ": not a file name");
  return check_target(target, path);
}

void pause_mid_write_for_testing(int milliseconds) { g_pause_mid_write_ms.store(milliseconds); }

Status write_file_atomically(const std::string& path, const std::string& bytes, Durability durability) {
  const fs::path target(path);
  if (Status s = check_output_path(path); !s.is_ok()) return s;
  remove_stale_temporaries(target);
  const std::string temp = temp_name(target);
  const TempGuard guard(temp);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return io_error(path + ": cannot create a temporary file beside it: " + errno_text() + "; nothing was replaced");
  Status s = write_all(fd, bytes);
  // fsync before rename: otherwise a power cut can leave the new name pointing at an empty file.
  if (s.is_ok() && durability == Durability::kFlushed && ::fsync(fd) != 0) s = io_error(errno_text());
  if (::close(fd) != 0 && s.is_ok()) s = io_error(errno_text());
  if (s.is_ok()) {
    std::error_code ec;
    fs::rename(temp, target, ec);
    if (ec) s = io_error(ec.message());
  }
  if (!s.is_ok()) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    return io_error(path + ": writing failed: " + s.message() + "; nothing was replaced");
  }
  return Status::ok();
}

}  // namespace untangle::io

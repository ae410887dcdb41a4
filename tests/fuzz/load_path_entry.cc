#include "load_path_entry.h"

#include <sys/inotify.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "io/character.h"
#include "rig/body.h"
#include "rig/skin_coverage.h"
#include "solver/energy.h"

namespace untangle::fuzz {

namespace {

namespace fs = std::filesystem;

// Bytes of the regular buffers beside the input: enough for a small mesh, so that a mutated URI
// that names them reaches the accessor checks with data behind it.
constexpr size_t kScratchBufferBytes = 4096;
// inotify events are a fixed header plus a name of at most NAME_MAX bytes.
constexpr size_t kEventBufferBytes = 64 * (sizeof(inotify_event) + NAME_MAX + 1);

[[noreturn]] void setup_failed(const std::string& what) {
  std::fprintf(stderr, "load-path fuzz harness: %s\n", what.c_str());
  std::abort();
}

void write_file(const fs::path& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) setup_failed("cannot write " + path.string());
}

// The scratch folder (see load_path_entry.h) and the inotify watch that sees the canary opened.
class Scratch {
 public:
  Scratch() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/untangle-fuzz-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) setup_failed("mkdtemp " + pattern + ": " + std::strerror(errno));
    root_ = pattern;
    folder_ = root_ / "in";
    fs::create_directories(folder_ / "sub");
    fs::create_directories(folder_ / kScratchDirectory);
    std::vector<uint8_t> bytes(kScratchBufferBytes);
    for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<uint8_t>(i * 7 + 3);
    write_file(root_ / "canary.bin", bytes.data(), bytes.size());
    write_file(folder_ / kScratchBuffer, bytes.data(), bytes.size());
    write_file(folder_ / kScratchSubBuffer, bytes.data(), bytes.size());
    if (::mkfifo((folder_ / kScratchFifo).c_str(), 0600) != 0) setup_failed(std::string("mkfifo: ") + std::strerror(errno));
    fs::create_symlink(kCanaryUri, folder_ / kScratchLinkOut);
    watch_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (watch_ < 0 || ::inotify_add_watch(watch_, root_.c_str(), IN_OPEN | IN_ACCESS) < 0)
      setup_failed(std::string("inotify: ") + std::strerror(errno));
  }
  ~Scratch() {
    ::close(watch_);
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  const fs::path& folder() const { return folder_; }

  // Writes the input, under the name its first byte calls for; the other name is removed, so that
  // no input can read the one before it.
  std::string write_input(const uint8_t* data, size_t size) {
    const bool json = size > 0 && data[0] == '{';
    const fs::path path = folder_ / (json ? "input.gltf" : "input.glb");
    std::error_code ec;
    fs::remove(folder_ / (json ? "input.glb" : "input.gltf"), ec);
    write_file(path, data, size);
    return path.string();
  }

  // Whether the canary was opened or read since the last call (the events are drained).
  bool canary_touched() {
    bool touched = false;
    alignas(inotify_event) char buffer[kEventBufferBytes];
    for (;;) {
      const ssize_t n = ::read(watch_, buffer, sizeof buffer);
      if (n <= 0) break;
      for (ssize_t at = 0; at < n;) {
        const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
        if (event->len > 0 && std::strcmp(event->name, "canary.bin") == 0) touched = true;
        at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
      }
    }
    return touched;
  }

 private:
  fs::path root_, folder_;
  int watch_ = -1;
};

// The default character, loaded once: the reference of the pose match.
const io::Character& default_character() {
  static const io::Character character = [] {
    StatusOr<io::Character> c = io::load_character(UNTANGLE_DEFAULT_CHARACTER);
    if (!c.is_ok()) setup_failed("the default character does not load: " + c.status().message());
    return std::move(c.value());
  }();
  return character;
}

bool finite(const VecX& v) { return v.allFinite(); }

std::string check_refusal(const Status& status, const std::string& path) {
  if (status.code() == StatusCode::kInternal) return "an internal error (a bug by its own words): " + status.message();
  if (status.message().rfind(path, 0) != 0) return "a refusal that does not start with the file's path: " + status.message();
  return "";
}

std::string check_animations(const io::Character& ch) {
  const int joints = ch.skeleton.joint_count();
  for (const io::NamedAnimation& a : ch.animations) {
    const rig::KeyedMotion& k = a.keys;
    if (k.rotation.size() != k.times.size()) return "animation '" + a.name + "' has a rotation list per key of another count";
    for (size_t i = 0; i < k.times.size(); ++i) {
      if (!std::isfinite(k.times[i])) return "animation '" + a.name + "' has a key time that is not finite";
      if (i > 0 && k.times[i] < k.times[i - 1]) return "animation '" + a.name + "' has key times that go back";
      if (static_cast<int>(k.rotation[i].size()) != joints) return "animation '" + a.name + "' keys another joint count";
      for (const Quat& r : k.rotation[i])
        if (!r.coeffs().allFinite()) return "animation '" + a.name + "' has a rotation that is not finite";
    }
  }
  return "";
}

// What `info` computes from a loaded character: its body, energy and skin coverage.
std::string check_character(const io::Character& ch) {
  const rig::Skeleton& s = ch.skeleton;
  if (s.joint_count() < 1) return "a character without joints was accepted";
  if (ch.pose.size() != s.coordinate_count()) return "the pose has another size than 3 per joint";
  if (!finite(ch.pose)) return "the pose has a coordinate that is not finite";
  if (ch.joint_nodes.size() != static_cast<size_t>(s.joint_count())) return "joint_nodes does not list every joint";
  const rig::Body body = rig::build_body(s);
  const solver::EnergySample e = solver::RepulsiveEnergy(s, body).evaluate(ch.pose);
  if (std::isnan(e.min_clearance)) return "the pose's minimum clearance is NaN";
  const rig::SkinCoverage cover = rig::skin_coverage(s, body, ch.skin);
  if (cover.vertices > 0 && !(cover.outside_fraction >= 0.0 && cover.outside_fraction <= 1.0))
    return "the skin coverage is not a fraction";
  return check_animations(ch);
}

// Both ways, as `interpolate A B` matches B to A: a match must give a finite pose of the target's size.
std::string check_match(const io::Character& target, const io::Character& source, bool* matched) {
  const Status same = io::check_same_character(target, source);
  const StatusOr<VecX> q = io::match_pose(target, source);
  if (same.is_ok() != q.is_ok()) return "check_same_character and match_pose disagree";
  if (!q.is_ok()) return "";
  *matched = true;
  if (q->size() != target.skeleton.coordinate_count()) return "the matched pose has another size than the target's";
  if (!finite(*q)) return "the matched pose has a coordinate that is not finite";
  return "";
}

Scratch& scratch() {
  static Scratch folder;
  return folder;
}

}  // namespace

std::string scratch_folder() { return scratch().folder().string(); }

LoadPathOutcome run_load_path(const uint8_t* data, size_t size) {
  Scratch& folder = scratch();
  const io::Character& reference = default_character();
  LoadPathOutcome out;
  const std::string path = folder.write_input(data, size);
  const StatusOr<io::Character> loaded = io::load_character(path);
  if (folder.canary_touched()) {
    out.violation = "a file outside the input's folder was opened (the canary)";
    return out;
  }
  if (!loaded.is_ok()) {
    out.refusal = loaded.status().message();
    out.violation = check_refusal(loaded.status(), path);
    return out;
  }
  out.loaded = true;
  out.violation = check_character(*loaded);
  if (out.violation.empty()) out.violation = check_match(reference, *loaded, &out.matched);
  if (out.violation.empty()) out.violation = check_match(*loaded, reference, &out.matched);
  return out;
}

}  // namespace untangle::fuzz

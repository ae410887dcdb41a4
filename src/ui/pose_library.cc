#include "ui/pose_library.h"

#include <algorithm>
#include <filesystem>

namespace untangle::ui {
namespace fs = std::filesystem;

std::vector<PoseEntry> find_pose_library(const std::vector<std::string>& asset_dirs) {
  for (const std::string& dir : asset_dirs) {
    if (dir.empty()) continue;
    std::vector<PoseEntry> poses;
    std::error_code ec;
    fs::directory_iterator it(fs::path(dir) / "poses", ec);
    if (ec) continue;
    for (; it != fs::directory_iterator(); it.increment(ec)) {
      if (ec) break;
      const fs::path& p = it->path();
      if (p.extension() != ".glb" || p.filename().string()[0] == '.') continue;
      std::string label = p.stem().string();
      std::replace(label.begin(), label.end(), '_', ' ');
      poses.push_back({label, p.string()});
    }
    if (poses.empty()) continue;
    std::sort(poses.begin(), poses.end(), [](const PoseEntry& a, const PoseEntry& b) { return a.path < b.path; });
    return poses;
  }
  return {};
}

}  // namespace untangle::ui

#pragma once
// The pose library (assets/poses/*.glb) for the "Poses" menu, looked for as the editor looks for
// its default file: in the working directory's assets/ first, then in the asset directory the
// binary was built with.
#include <string>
#include <vector>

namespace untangle::ui {

struct PoseEntry {
  std::string label;  // "hands behind back" for hands_behind_back.glb
  std::string path;
};

// The .glb files of <dir>/poses for the first dir of asset_dirs that has any, sorted by name.
std::vector<PoseEntry> find_pose_library(const std::vector<std::string>& asset_dirs);

}  // namespace untangle::ui

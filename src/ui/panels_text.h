#pragma once
// Small text helpers and the layout shared by the panels and the dialogs (ImGui edits fixed char
// buffers).
#include <cstddef>
#include <cstdio>
#include <string>

namespace untangle::ui {

// The fixed layout (pixels): the status bar at the bottom, the timeline above it, the Solve panel
// down the right.
constexpr float kStatusHeight = 24.0f;
constexpr float kSideWidth = 300.0f;
constexpr float kTimelineHeight = 96.0f;

inline void copy_path(char* buffer, std::size_t size, const std::string& s) { std::snprintf(buffer, size, "%s", s.c_str()); }

// "dir/name.glb" with its extension replaced by `suffix` ("dir/name_pose.glb").
inline std::string stem_with(const std::string& path, const char* suffix) {
  const std::size_t dot = path.rfind('.');
  return (dot == std::string::npos ? path : path.substr(0, dot)) + suffix;
}

}  // namespace untangle::ui

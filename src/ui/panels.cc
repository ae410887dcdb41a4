#include "ui/panels.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "ui/keys.h"
#include "ui/panels_text.h"

namespace untangle::ui {
namespace {

constexpr float kStatusHeight = 24.0f;
constexpr float kSideWidth = 300.0f;
constexpr float kTimelineHeight = 74.0f;

}  // namespace

void Panels::report(Editor& editor, const Status& status, const std::string& success) {
  if (status.is_ok()) note_ = success;
  else editor.messages().push_back(status.message());
}

void Panels::request_close(const Editor& editor) {
  if (editor.dirty()) confirm_close_ = true;
  else quit_ = true;
}

void Panels::draw(Editor& editor, Viewport& viewport, double fps) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.KeyCtrl && !io.WantTextInput && path_dialog_ == PathDialog::kNone) {
    if (ImGui::IsKeyPressed(keys::kO, false)) {
      show_file_dialog(PathDialog::kOpen, editor.path());
    } else if (ImGui::IsKeyPressed(keys::kS, false) && editor.has_character()) {
      show_file_dialog(PathDialog::kSavePose, stem_with(editor.path(), "_pose.glb"));
    }
  }
  menu_bar(editor, viewport);
  solve_panel(editor);
  pose_panel(editor, viewport);
  timeline_panel(editor);
  status_bar(editor, fps);
  dialogs(editor, viewport);
}

void Panels::menu_bar(Editor& editor, Viewport& viewport) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) show_file_dialog(PathDialog::kOpen, editor.path());
    if (ImGui::BeginMenu("Open Recent", !editor.recent_files().empty())) {
      for (const std::string& p : editor.recent_files()) {
        if (ImGui::MenuItem(p.c_str())) {
          const std::string path = p;  // open() reorders the list
          open_file(editor, viewport, path);
          break;
        }
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save Pose...", "Ctrl+S", false, editor.has_character())) {
      show_file_dialog(PathDialog::kSavePose, stem_with(editor.path(), "_pose.glb"));
    }
    if (ImGui::MenuItem("Export Motion...", nullptr, false, !editor.timeline().empty())) {
      show_file_dialog(PathDialog::kExportMotion, stem_with(editor.path(), "_motion.glb"));
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) request_close(editor);
    ImGui::EndMenu();
  }
  poses_menu(editor, viewport);
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, editor.can_undo())) editor.undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, editor.can_redo())) editor.redo();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Mesh", nullptr, &viewport.toggles.mesh);
    ImGui::MenuItem("Capsules", nullptr, &viewport.toggles.capsules);
    ImGui::MenuItem("Joints and bones", nullptr, &viewport.toggles.joints);
    ImGui::MenuItem("Closest pairs", nullptr, &viewport.toggles.clearance);
    ImGui::MenuItem("Rotate gizmo", nullptr, &viewport.toggles.gizmo);
    ImGui::Separator();
    if (ImGui::MenuItem("Front", "1")) viewport.camera.yaw = 0, viewport.camera.pitch = 0;
    if (ImGui::MenuItem("Side", "3")) viewport.camera.yaw = 0.5 * kPi, viewport.camera.pitch = 0;
    if (ImGui::MenuItem("Top", "7")) viewport.camera.yaw = 0, viewport.camera.pitch = 89.0 * kDegToRad;
    if (ImGui::MenuItem("Frame", "F")) viewport.frame(editor, editor.selected() >= 0);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void Panels::open_file(Editor& editor, Viewport& viewport, const std::string& path) {
  report(editor, editor.open(path), "Opened " + path);
  viewport.frame(editor, false);
}

const std::vector<PoseEntry>& Panels::pose_library() {
  if (!poses_listed_) {
    poses_ = find_pose_library(asset_dirs);
    poses_listed_ = true;
  }
  return poses_;
}

void Panels::poses_menu(Editor& editor, Viewport& viewport) {
  if (!ImGui::BeginMenu("Poses")) return;
  if (ImGui::IsWindowAppearing()) poses_listed_ = false;  // files may have come or gone
  const std::vector<PoseEntry> poses = pose_library();  // a copy: opening may not disturb the loop
  if (poses.empty()) ImGui::TextDisabled("No assets/poses/*.glb found");
  for (const PoseEntry& pose : poses) {
    if (ImGui::MenuItem(pose.label.c_str(), nullptr, editor.path() == pose.path)) {
      open_file(editor, viewport, pose.path);
      break;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", pose.path.c_str());
  }
  ImGui::EndMenu();
}

void Panels::show_file_dialog(PathDialog which, const std::string& file) {
  path_dialog_ = which;
  browser_.start_at(file);
  browser_.set_filter("");
  const std::size_t slash = file.rfind('/');
  copy_path(path_buffer_, sizeof(path_buffer_), slash == std::string::npos ? file : file.substr(slash + 1));
  open_path_popup_ = true;
}

void Panels::solve_panel(Editor& editor) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(display.x - kSideWidth, top), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kSideWidth, display.y - top - kStatusHeight - kTimelineHeight), ImGuiCond_Always);
  ImGui::Begin("Solve", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  int mode = editor.mode() == SolveMode::kUnfold ? 0 : 1;
  if (ImGui::RadioButton("Unfold", &mode, 0)) editor.set_mode(SolveMode::kUnfold);
  ImGui::SameLine();
  if (ImGui::RadioButton("Interpolate", &mode, 1)) editor.set_mode(SolveMode::kInterpolate);
  if (editor.mode() == SolveMode::kInterpolate) {
    for (int s = 0; s < 2; ++s) {
      if (s) ImGui::SameLine();
      if (ImGui::Button(s ? "Set B" : "Set A")) editor.set_slot(s);
    }
    for (int s = 0; s < 2; ++s) {
      if (s) ImGui::SameLine();
      if (slot_preview[s]) {
        // GL textures are bottom-up: flip v.
        ImGui::Image(slot_preview[s], ImVec2(112, 112), ImVec2(0, 1), ImVec2(1, 0));
      } else {
        ImGui::Dummy(ImVec2(112, 112));
      }
    }
    for (int s = 0; s < 2; ++s) {
      double c = 0.0;
      if (editor.has_slot(s)) {
        const double e = editor.energy_of(editor.slot(s), &c);
        ImGui::Text("%s: energy %.3g, clearance %.0f mm", s ? "B" : "A", e, 1000.0 * c);
      } else {
        ImGui::TextDisabled("%s: not set", s ? "B" : "A");
      }
    }
  }
  const bool running = editor.running() && editor.snapshot().state == runtime::RunState::kRunning;
  if (ImGui::Button(running ? "Pause" : "Play", ImVec2(60, 0))) running ? editor.pause() : editor.play();
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  play_button_x = 0.5f * (lo.x + hi.x);
  play_button_y = 0.5f * (lo.y + hi.y);
  ImGui::SameLine();
  if (ImGui::Button("Step")) editor.step();
  ImGui::SameLine();
  if (ImGui::Button("Reset")) editor.reset();
  int spf = editor.steps_per_frame();
  if (ImGui::SliderInt("steps/batch", &spf, 1, 50)) editor.set_steps_per_frame(spf);

  const runtime::Snapshot& snap = editor.snapshot();
  ImGui::Text("state: %s   step %d", editor.view() == View::kEdit ? "editing" : runtime::run_state_name(snap.state),
              snap.step);
  if (!snap.status.empty()) ImGui::TextWrapped("%s", snap.status.c_str());
  const std::vector<runtime::Sample>& samples = editor.samples();
  std::vector<float> log_energy, clearance;
  for (const runtime::Sample& s : samples) {
    log_energy.push_back(std::isfinite(s.energy) && s.energy > 0 ? float(std::log10(s.energy)) : 0.0f);
    clearance.push_back(float(1000.0 * s.min_clearance));
  }
  char overlay[64];
  std::snprintf(overlay, sizeof(overlay), "%s", samples.empty() ? "" : "");
  if (!samples.empty()) std::snprintf(overlay, sizeof(overlay), "E %.4g", samples.back().energy);
  ImGui::Text("energy (log10)");
  ImGui::PlotLines("##energy", log_energy.data(), int(log_energy.size()), 0, overlay, FLT_MAX, FLT_MAX,
                   ImVec2(kSideWidth - 20, 90));
  if (!samples.empty()) std::snprintf(overlay, sizeof(overlay), "%.1f mm", clearance.back());
  ImGui::Text("min clearance (mm)");
  // From zero up: how far from touching reads at a glance (autoscale would flatten a steady run).
  float scale_top = 1.0f;
  for (float c : clearance) scale_top = std::isfinite(c) ? std::max(scale_top, 1.2f * c) : scale_top;
  ImGui::PlotLines("##clearance", clearance.data(), int(clearance.size()), 0, overlay, 0.0f, scale_top,
                   ImVec2(kSideWidth - 20, 90));
  if (editor.view() != View::kEdit && ImGui::Button("Use shown pose")) editor.adopt_shown_pose();
  ImGui::End();
}

void Panels::pose_panel(Editor& editor, Viewport& viewport) {
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(8, top + 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(230, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("Pose", nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize);
  if (!editor.has_character()) {
    ImGui::TextWrapped("Open a .glb or .gltf character (File > Open, or drop it on the window).");
    ImGui::End();
    return;
  }
  const int j = editor.selected();
  if (j >= 0) {
    ImGui::Text("joint: %s", editor.character().skeleton.joint(j).name.c_str());
    bool pinned = editor.is_pinned(j);
    if (ImGui::Checkbox("pinned (P)", &pinned)) editor.toggle_pin(j);
  } else {
    ImGui::TextDisabled("click a joint to select it");
  }
  ImGui::Text("%d pins", int(editor.pins().size()));
  ImGui::TextDisabled("drag: collision-aware; Ctrl: pass through");
  ImGui::TextDisabled("drag a ring, or arrows, PgUp/PgDn: rotate");
  if (viewport.last_drag_blocked()) ImGui::TextColored(ImVec4(1, 0.6f, 0.3f, 1), "a limb is in the way");
  ImGui::Checkbox("mesh", &viewport.toggles.mesh);
  ImGui::SameLine();
  ImGui::Checkbox("capsules", &viewport.toggles.capsules);
  ImGui::Checkbox("joints", &viewport.toggles.joints);
  ImGui::SameLine();
  ImGui::Checkbox("closest pairs", &viewport.toggles.clearance);
  ImGui::End();
}

void Panels::timeline_panel(Editor& editor) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, display.y - kStatusHeight - kTimelineHeight), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(display.x, kTimelineHeight), ImGuiCond_Always);
  ImGui::Begin("Timeline", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  Timeline& t = editor.timeline();
  if (t.empty()) {
    ImGui::TextDisabled("No motion yet: press Play; the finished run becomes a motion here.");
  } else {
    if (ImGui::Button(t.playing ? "||" : ">", ImVec2(30, 0))) t.playing = !t.playing;
    ImGui::SameLine();
    ImGui::Checkbox("loop", &t.loop);
    ImGui::SameLine();
    float time = float(t.time());
    ImGui::SetNextItemWidth(display.x - 330);
    if (ImGui::SliderFloat("##time", &time, 0.0f, float(t.motion().duration()), "%.2f s")) {
      t.playing = false;
      t.set_time(time);
    }
    ImGui::SameLine();
    ImGui::Text("frame %d / %d @ %.0f fps", t.frame(), int(t.motion().frames.size()) - 1, t.motion().fps);
  }
  ImGui::End();
}

void Panels::status_bar(const Editor& editor, double fps) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, display.y - kStatusHeight), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(display.x, kStatusHeight), ImGuiCond_Always);
  ImGui::Begin("##status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                        ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
  double clearance = 0.0;
  const double energy = editor.has_character() ? editor.energy_of(editor.shown_pose(), &clearance) : 0.0;
  ImGui::Text("energy %.4g | min clearance %.1f mm | solver %.0f steps/s | %.0f fps | %s%s%s%s", energy,
              1000.0 * clearance, editor.solver_steps_per_second(), fps,
              editor.path().empty() ? "no file" : editor.path().c_str(), editor.dirty() ? " *" : "",
              note_.empty() ? "" : " | ", note_.c_str());
  ImGui::End();
}

}  // namespace untangle::ui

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
void Panels::report(Editor& editor, const Status& status, const std::string& success) {
  if (status.is_ok()) note_ = success;
  else editor.messages().push_back(status.message());
}

void Panels::request_close(const Editor& editor) {
  if (!editor.needs_confirmation(Action::kQuit).empty()) confirm_close_ = true;
  else quit_ = true;
}

void Panels::draw(Editor& editor, Viewport& viewport, double fps) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.KeyCtrl && !io.WantTextInput && path_dialog_ == PathDialog::kNone) {
    if (ImGui::IsKeyPressed(keys::kO, false)) {
      show_file_dialog(PathDialog::kOpen, editor.path());
    } else if (ImGui::IsKeyPressed(keys::kS, false) && editor.has_character()) {
      show_file_dialog(PathDialog::kSavePose, editor.quick_save_path());
    }
  }
  menu_bar(editor, viewport);
  solve_panel(editor);
  pose_panel(editor, viewport);
  timeline_panel(editor);
  status_bar(editor, fps);
  touching_overlay(editor, viewport);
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
          request_open(editor, viewport, path);
          break;
        }
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save Pose As...", "Ctrl+S", false, editor.has_character())) {
      show_file_dialog(PathDialog::kSavePose, editor.quick_save_path());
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

void Panels::request_open(Editor& editor, Viewport& viewport, const std::string& path) {
  guarded(editor, Action::kOpen, [this, &editor, &viewport, path] { open_file(editor, viewport, path); });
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
      request_open(editor, viewport, pose.path);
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
  const std::string warning = editor.touching_warning();
  if (!warning.empty()) {
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 280.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.35f, 1.0f), "%s", warning.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("Separate")) editor.separate();
  }
  if (!editor.drag_note().empty()) {
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 280.0f);
    ImGui::TextColored(ImVec4(1, 0.6f, 0.3f, 1), "%s", editor.drag_note().c_str());
    ImGui::PopTextWrapPos();
  } else if (viewport.last_drag_blocked()) {
    ImGui::TextColored(ImVec4(1, 0.6f, 0.3f, 1), "a limb is in the way");
  }
  ImGui::Checkbox("mesh", &viewport.toggles.mesh);
  ImGui::SameLine();
  ImGui::Checkbox("capsules", &viewport.toggles.capsules);
  ImGui::Checkbox("joints", &viewport.toggles.joints);
  ImGui::SameLine();
  ImGui::Checkbox("closest pairs", &viewport.toggles.clearance);
  legend(editor);
  ImGui::End();
}

void Panels::status_bar(const Editor& editor, double fps) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, display.y - kStatusHeight), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(display.x, kStatusHeight), ImGuiCond_Always);
  ImGui::Begin("##status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                        ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
  const runtime::PoseReading r = editor.reading_of(editor.shown_pose());
  // The closest pair a limb can change, named: the spine's own pairs sit a fixed few centimetres
  // apart and would hold a plain minimum there whatever the limbs do.
  char clearance[320];
  if (r.closest_limb_pair >= 0) {
    std::snprintf(clearance, sizeof(clearance), "closest limbs %.1f mm (%s)", 1000.0 * r.limb_clearance,
                  editor.pair_name(r.closest_limb_pair).c_str());
  } else {
    std::snprintf(clearance, sizeof(clearance), "min clearance %.1f mm", 1000.0 * r.min_clearance);
  }
  const auto [pair, selected] = editor.selected_clearance(editor.shown_pose());
  if (pair >= 0 && pair != r.closest_limb_pair) {
    // The limb being posed: how far it is from anything, even while another pair is closer.
    const std::size_t used = std::strlen(clearance);
    std::snprintf(clearance + used, sizeof(clearance) - used, " | %s %.1f mm (%s)",
                  editor.character().skeleton.joint(editor.selected()).name.c_str(), 1000.0 * selected,
                  editor.pair_name(pair).c_str());
  }
  ImGui::Text("energy %.4g | %s | solver %.0f steps/s | %.0f fps | %s%s%s%s", r.energy, clearance,
              editor.solver_steps_per_second(), fps, editor.path().empty() ? "no file" : editor.path().c_str(),
              editor.dirty() ? " *" : "", note_.empty() ? "" : " | ", note_.c_str());
  ImGui::End();
}

}  // namespace untangle::ui

// The editor's modal dialogs: the file browser (open, save pose, export motion), problems, the
// autosave offer and the unsaved-changes question on closing. Split from panels.cc, which holds
// the always-visible panels.
#include <imgui.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "ui/panels.h"
#include "ui/keys.h"
#include "ui/panels_text.h"

namespace untangle::ui {

void Panels::file_dialog(Editor& editor, Viewport& viewport) {
  ImGui::SetNextWindowSize(ImVec2(560, 0), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal("File", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const char* what = path_dialog_ == PathDialog::kOpen ? "Open character, pose or motion (.glb/.gltf)"
                     : path_dialog_ == PathDialog::kSavePose ? "Save pose as (the saved file becomes the document)"
                     : path_dialog_ == PathDialog::kExportMotion ? "Export motion as"
                     : path_dialog_ == PathDialog::kSlotA ? "Pose A from a file of this character"
                                                          : "Pose B from a file of this character";
  ImGui::Text("%s", what);
  if (ImGui::Button("Up")) browser_.up();
  ImGui::SameLine();
  ImGui::TextDisabled("%s", browser_.directory().c_str());
  char filter[128];
  copy_path(filter, sizeof(filter), browser_.filter());
  ImGui::SetNextItemWidth(200);
  if (ImGui::InputTextWithHint("##filter", "filter", filter, sizeof(filter))) browser_.set_filter(filter);

  // Folders first (a click enters), then .glb/.gltf files (a click picks, a double click confirms).
  std::string enter_folder;
  bool confirm = false;
  ImGui::BeginChild("##entries", ImVec2(540, 260), true);
  const std::vector<BrowserEntry> entries = browser_.visible();
  if (entries.empty()) ImGui::TextDisabled("no folders or .glb/.gltf files here");
  for (const BrowserEntry& e : entries) {
    if (e.folder) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.95f, 0.80f, 0.45f, 1.0f));
      if (ImGui::Selectable((e.name + "/").c_str(), false)) enter_folder = e.name;
      ImGui::PopStyleColor();
    } else {
      const bool picked = e.name == path_buffer_;
      if (ImGui::Selectable(e.name.c_str(), picked, ImGuiSelectableFlags_AllowDoubleClick)) {
        copy_path(path_buffer_, sizeof(path_buffer_), e.name);
        if (ImGui::IsMouseDoubleClicked(0)) confirm = true;
      }
    }
  }
  ImGui::EndChild();
  if (!enter_folder.empty()) browser_.enter(enter_folder);

  ImGui::SetNextItemWidth(540);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  confirm |= ImGui::InputTextWithHint("##path", "name, or a path", path_buffer_, sizeof(path_buffer_),
                                      ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::TextDisabled("a name is taken in this folder; a path with '/' as typed");
  confirm |= ImGui::Button("OK", ImVec2(80, 0));
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel", ImVec2(80, 0));
  if (confirm && browser_.names_folder(path_buffer_)) {
    // A typed folder: go there instead of opening it.
    browser_.set_directory(browser_.resolve(path_buffer_));
    path_buffer_[0] = 0;
  } else if (confirm && path_buffer_[0] != 0) {
    const std::string path = browser_.resolve(path_buffer_);
    if (path_dialog_ == PathDialog::kOpen) {
      request_open(editor, viewport, path);
    } else if (path_dialog_ == PathDialog::kSlotA || path_dialog_ == PathDialog::kSlotB) {
      const int slot = path_dialog_ == PathDialog::kSlotB ? 1 : 0;
      report(editor, editor.set_slot_from_file(slot, path), std::string(slot ? "B" : "A") + " from " + path);
    } else if (path_dialog_ == PathDialog::kSavePose) {
      report(editor, editor.save_pose(path), "Saved " + path);
    } else {
      report(editor, editor.export_motion(path), "Exported " + path);
    }
    path_dialog_ = PathDialog::kNone;
    ImGui::CloseCurrentPopup();
  }
  if (cancel) {
    path_dialog_ = PathDialog::kNone;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void Panels::dialogs(Editor& editor, Viewport& viewport) {
  if (open_path_popup_) {
    ImGui::OpenPopup("File");
    open_path_popup_ = false;
  }
  file_dialog(editor, viewport);

  if (message_.empty() && !editor.messages().empty()) {
    message_ = editor.messages().front();
    editor.messages().erase(editor.messages().begin());
    ImGui::OpenPopup("Problem");
  }
  if (ImGui::BeginPopupModal("Problem", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(480);
    ImGui::TextWrapped("%s", message_.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK")) {
      message_.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  if (confirm_close_) {
    ImGui::OpenPopup("Unsaved changes");
    confirm_close_ = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s", editor.needs_confirmation(Action::kQuit).c_str());
    ImGui::TextDisabled("Save writes %s", save_targets(editor).c_str());
    if (ImGui::Button("Save and quit")) {
      quit_ = save_work(editor);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Quit without saving")) {
      editor.discard_autosave();
      discarded_ = quit_ = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  confirm_dialog(editor);

  if (offer_autosave_) {
    ImGui::OpenPopup("Restore autosave?");
    offer_autosave_ = false;
  }
  if (ImGui::BeginPopupModal("Restore autosave?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("An autosave from an earlier session exists:\n%s", editor.autosave_path().c_str());
    if (ImGui::Button("Restore")) {
      autosave_unanswered_ = false;
      report(editor, editor.restore_autosave(), "Restored the autosave");
      viewport.frame(editor, false);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      autosave_unanswered_ = false;
      editor.discard_autosave();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void Panels::guarded(Editor& editor, Action action, std::function<void()> run) {
  const std::string question = editor.needs_confirmation(action);
  if (question.empty()) {
    run();
    return;
  }
  pending_ = {action, question, std::move(run)};
  open_confirm_popup_ = true;  // opened at the top level in dialogs(), never inside another popup
}

std::string Panels::save_targets(const Editor& editor) const {
  std::string where;
  if (editor.dirty()) where = "the pose to " + editor.quick_save_path();
  if (editor.motion_unexported())
    where += (where.empty() ? "" : " and ") + std::string("the motion to ") + editor.quick_export_path();
  return where;
}

bool Panels::save_work(Editor& editor) {
  const std::string pose_to = editor.quick_save_path(), motion_to = editor.quick_export_path();
  if (editor.motion_unexported()) {
    Status s = editor.export_motion(motion_to);
    report(editor, s, "Exported " + motion_to);
    if (!s.is_ok()) return false;
  }
  if (editor.dirty()) {
    Status s = editor.save_pose(pose_to);
    report(editor, s, "Saved " + pose_to);
    if (!s.is_ok()) return false;
  }
  return true;
}

void Panels::confirm_dialog(Editor& editor) {
  if (open_confirm_popup_) {
    ImGui::OpenPopup("Keep your work?");
    open_confirm_popup_ = false;
  }
  if (!ImGui::BeginPopupModal("Keep your work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("%s", pending_.question.c_str());
  ImGui::TextDisabled("Save writes %s", save_targets(editor).c_str());
  std::function<void()> run;
  if (ImGui::Button("Save")) {
    if (save_work(editor)) run = pending_.run;
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard")) {
    run = pending_.run;
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(keys::kEscape, false)) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  if (run) {
    pending_ = {};
    run();
  }
}

}  // namespace untangle::ui

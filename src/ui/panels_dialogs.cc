// The editor's modal dialogs: the file browser (open, save pose, export motion), problems, the
// autosave offer and the unsaved-changes question on closing. Split from panels.cc, which holds
// the always-visible panels.
#include <imgui.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "ui/panels.h"
#include "ui/panels_text.h"

namespace untangle::ui {

void Panels::file_dialog(Editor& editor, Viewport& viewport) {
  ImGui::SetNextWindowSize(ImVec2(560, 0), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal("File", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const char* what = path_dialog_ == PathDialog::kOpen ? "Open character or pose (.glb/.gltf)"
                     : path_dialog_ == PathDialog::kSavePose ? "Save pose as" : "Export motion as";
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
      open_file(editor, viewport, path);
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
    ImGui::Text("The pose has changes that are not saved.");
    if (ImGui::Button("Save and quit")) {
      Status s = editor.save_pose(stem_with(editor.path(), "_pose.glb"));
      report(editor, s, "Saved");
      quit_ = s.is_ok();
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

}  // namespace untangle::ui

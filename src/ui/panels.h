#pragma once
// The editor's ImGui panels: menu bar, the Solve panel (mode, Play/Pause/Step/Reset, steps per
// frame, A/B slots, live plots), the Pose panel, the timeline, the status bar and the modal
// dialogs (open/save paths, errors, unsaved changes, autosave restore).
#include <functional>
#include <string>
#include <vector>

#include "ui/editor.h"
#include "ui/file_browser.h"
#include "ui/pose_library.h"
#include "ui/viewport.h"

struct ImVec2;  // imgui.h, in the .cc files that draw

namespace untangle::ui {

class Panels {
 public:
  // Draws every panel for this frame; fps is the render rate shown in the status bar.
  void draw(Editor& editor, Viewport& viewport, double fps);

  // The window's close button: quits at once when nothing would be lost (unsaved pose edits, an
  // unexported motion), else asks.
  void request_close(const Editor& editor);
  bool quit() const { return quit_; }
  bool discarded() const { return discarded_; }  // the user chose to quit without saving
  void offer_autosave() { offer_autosave_ = autosave_unanswered_ = true; }
  // The restore question is still open: the autosave must survive this session's exit.
  bool autosave_unanswered() const { return autosave_unanswered_; }

  // Opens a file the way every menu does (File > Open, Open Recent, Poses): on failure the UI shows
  // the message and what was open stays; on success the view frames the new pose.
  void open_file(Editor& editor, Viewport& viewport, const std::string& path);
  // As open_file, but asks first when unsaved work would be lost (a file dropped on the window).
  void request_open(Editor& editor, Viewport& viewport, const std::string& path);

  // Where the "Poses" menu looks for poses/*.glb, in order (the app adds the built-in asset dir).
  std::vector<std::string> asset_dirs = {"assets"};
  // The "Poses" menu's entries, listed on first use and again each time the menu opens.
  const std::vector<PoseEntry>& pose_library();

  // The file dialog's browser (tests drive its state; the modal draws it).
  FileBrowser& browser() { return browser_; }

  // Where the Play button was drawn last frame (screen pixels): the scripted UI tests click it.
  float play_button_x = 0, play_button_y = 0;
  // Thumbnails of the A/B slots, rendered by the app (null: none).
  void* slot_preview[2] = {nullptr, nullptr};

 private:
  void menu_bar(Editor& editor, Viewport& viewport);
  // panels_solve.cc: the Solve panel, its A/B slots and plots.
  void solve_panel(Editor& editor);
  void run_controls(Editor& editor);
  void slot_controls(Editor& editor);
  void plots(const Editor& editor);
  // The touching pairs drawn over the viewport (thick red, named), and the warning banner.
  void touching_overlay(const Editor& editor, const Viewport& viewport);
  // Colour keys of joints, pairs and the ghost (the Pose panel).
  void legend(const Editor& editor);
  // Asks first when `action` would lose work (needs_confirmation), else runs it now.
  void guarded(Editor& editor, Action action, std::function<void()> run);
  void confirm_dialog(Editor& editor);
  // What Save would write where ("the pose to a/b_pose.glb and the motion to a/b_motion.glb").
  std::string save_targets(const Editor& editor) const;
  // Saves the pose (if edited) and exports the motion (if unexported) there; false on a failure.
  bool save_work(Editor& editor);
  void pose_panel(Editor& editor, Viewport& viewport);
  void timeline_panel(Editor& editor);
  // Repair mode (panels_repair.cc).
  void span_marks(const Editor& editor, const ImVec2& lo, const ImVec2& hi);
  void repair_controls(Editor& editor);
  void repair_report(const Editor& editor);
  void status_bar(const Editor& editor, double fps);
  void dialogs(Editor& editor, Viewport& viewport);
  void file_dialog(Editor& editor, Viewport& viewport);
  void poses_menu(Editor& editor, Viewport& viewport);
  void report(Editor& editor, const Status& status, const std::string& success);

  enum class PathDialog { kNone, kOpen, kSavePose, kExportMotion, kSlotA, kSlotB };
  PathDialog path_dialog_ = PathDialog::kNone;
  // Opens the file dialog in the folder of `file`, with its name typed in.
  void show_file_dialog(PathDialog which, const std::string& file);
  bool open_path_popup_ = false;
  char path_buffer_[1024] = {0};
  std::string message_;
  bool confirm_close_ = false, quit_ = false, discarded_ = false, offer_autosave_ = false;
  bool autosave_unanswered_ = false;
  std::string note_;  // last success, shown in the status bar
  FileBrowser browser_;
  std::vector<PoseEntry> poses_;
  bool poses_listed_ = false;
  float repair_margin_mm_ = 2.0f;  // Repair's margin (solver::RepairOptions::margin, the CLI's default)
  // The action waiting for an answer to "save first?", and what it would lose.
  struct Pending {
    Action action = Action::kOpen;
    std::string question;
    std::function<void()> run;
  };
  Pending pending_;
  bool open_confirm_popup_ = false;
};

}  // namespace untangle::ui

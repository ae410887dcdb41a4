#pragma once
// The editor's state and logic with no window, no GL and no ImGui: the open character, the pose
// being edited, selection, pins, drag IK, undo/redo, the solver run (through runtime::SolverThread)
// and the resulting motion. The ImGui panels and the viewport only call into this class, so tests
// drive it directly.
#include <memory>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/types.h"
#include "io/character.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"
#include "rig/pin.h"
#include "runtime/pose_tools.h"
#include "runtime/solver_thread.h"
#include "ui/timeline.h"
#include "ui/undo_stack.h"

namespace untangle::ui {

enum class SolveMode { kUnfold, kInterpolate };
// What the viewport shows: the pose being edited, the solver's newest state, or the solved motion.
enum class View { kEdit, kSolving, kMotion };

class Editor {
 public:
  // state_dir: where autosave.glb and recent.txt live ("" disables both).
  explicit Editor(std::string state_dir = "");
  ~Editor();

  // --- files (editor_files.cc) ---
  // On failure nothing changes (what was open stays open) and the status names file and problem.
  Status open(const std::string& path);
  Status save_pose(const std::string& path);
  Status export_motion(const std::string& path);
  const std::vector<std::string>& recent_files() const { return recent_; }
  std::string autosave_path() const;
  bool autosave_available() const;  // an autosave from an earlier session exists
  Status restore_autosave();
  void discard_autosave();
  void autosave_now();

  bool has_character() const { return doc_ != nullptr; }
  const io::Character& character() const;
  const rig::Body& body() const;
  const rig::JointFrames& bind_frames() const;  // forward kinematics at q = 0 (the skin's bind pose)
  const std::string& path() const { return path_; }
  bool dirty() const { return dirty_; }
  // What the window's title says: the open file's name, marked when it has unsaved edits
  // ("legs_crossed.glb* - Untangle"), or "Untangle" with nothing open.
  std::string window_title() const;

  // --- pose editing ---
  const VecX& pose() const { return pose_; }
  // Records an undo entry and cancels any run (editing always wins over the solver).
  void set_pose(const VecX& q);
  int selected() const { return selected_; }
  void select(int joint) { selected_ = joint; }
  const std::vector<rig::Pin>& pins() const { return pins_; }
  bool is_pinned(int joint) const;
  void toggle_pin(int joint);  // pins the joint where it is now
  void rotate_selected(int axis, double radians);  // keys: turn one coordinate, within limits
  // The rotate gizmo, inside begin_drag/end_drag (one undo entry per drag): turns coordinate
  // `axis` of the selected joint by up to `radians`, within limits and, unless pass_through,
  // stopping short of other limbs (certified steps).
  runtime::DragResult turn_selected(int axis, double radians, bool pass_through);

  void begin_drag();
  // Moves the selected joint toward target (world); pass_through turns certified stepping off.
  // chain_length: the joints that move (runtime::DragOptions::chain_length; the limb by default).
  runtime::DragResult drag_to(const Vec3& target, bool pass_through,
                              int chain_length = runtime::DragOptions::kLimbChain);
  void end_drag();
  // Ends the drag putting the pose back as it was when it began (Escape in a modal G/R): no undo entry.
  void cancel_drag();
  bool dragging() const { return dragging_; }

  void undo();
  void redo();
  bool can_undo() const { return undo_.can_undo(); }
  bool can_redo() const { return undo_.can_redo(); }

  // --- solving ---
  SolveMode mode() const { return mode_; }
  void set_mode(SolveMode mode);
  void play();   // starts a run from the edit pose (or resumes a paused one)
  void pause();
  void step();   // one batch, paused
  void reset();  // cancels the run and shows the edit pose again
  int steps_per_frame() const { return steps_per_frame_; }
  void set_steps_per_frame(int steps);
  void set_slot(int slot);  // 0: A, 1: B, from the edit pose
  // The pose of another file of the same character (joints matched by name) into a slot.
  Status set_slot_from_file(int slot, const std::string& path);
  bool has_slot(int slot) const { return slots_[slot].size() > 0; }
  const VecX& slot(int slot) const { return slots_[slot]; }
  // Keeps the frame shown (solver state or motion frame) as the new edit pose.
  void adopt_shown_pose();

  // Once per frame: fetch the solver's newest state (never waits), advance the timeline, autosave.
  void update(double dt);

  View view() const { return view_; }
  const VecX& shown_pose() const;          // what the viewport draws now
  const VecX* ghost_pose() const;          // interpolate: the other front; nullptr otherwise
  const runtime::Snapshot& snapshot() const { return snapshot_; }
  const std::vector<runtime::Sample>& samples() const { return samples_; }
  bool running() const;
  double solver_steps_per_second() const { return steps_per_second_; }
  double last_fetch_ms() const { return last_fetch_ms_; }
  runtime::LockTimes lock_times() const { return solver_ ? solver_->lock_times() : runtime::LockTimes{}; }
  Timeline& timeline() { return timeline_; }
  const Timeline& timeline() const { return timeline_; }

  // Energy and minimum clearance of a pose (the status bar, and the scripted tests).
  double energy_of(const VecX& q, double* min_clearance = nullptr) const;
  // Per pair clearance of a pose (the closest-pair lines).
  std::vector<double> clearances_of(const VecX& q) const;

  // Messages for the UI (errors name the file); the panels pop them.
  std::vector<std::string>& messages() { return messages_; }

 private:
  struct Document;
  EditState edit_state() const { return {pose_, pins_}; }
  void restore(const EditState& state);
  void cancel_run();
  // A new run of the current mode from the edit pose (or slots A and B).
  void start_run(bool paused);
  void remember_recent(const std::string& path);
  void install(std::unique_ptr<Document> doc, const std::string& path);

  std::string state_dir_;
  std::unique_ptr<Document> doc_;
  std::unique_ptr<runtime::SolverThread> solver_;
  std::string path_;
  bool dirty_ = false;
  double since_autosave_ = 0.0;
  VecX pose_;
  std::vector<rig::Pin> pins_;
  int selected_ = -1;
  bool dragging_ = false;
  VecX drag_start_;
  UndoStack undo_;
  SolveMode mode_ = SolveMode::kUnfold;
  View view_ = View::kEdit;
  int steps_per_frame_ = 4;
  VecX slots_[2];
  runtime::Snapshot snapshot_;
  std::vector<runtime::Sample> samples_;
  bool motion_taken_ = false;  // the finished run's path is already on the timeline
  double steps_per_second_ = 0.0, rate_clock_ = 0.0, last_fetch_ms_ = 0.0;
  int rate_step_ = 0;
  Timeline timeline_;
  std::vector<std::string> recent_, messages_;
};

}  // namespace untangle::ui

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
#include "runtime/clip_repair.h"
#include "runtime/pose_tools.h"
#include "runtime/solver_thread.h"
#include "ui/timeline.h"
#include "ui/undo_stack.h"

namespace untangle::ui {

enum class SolveMode { kUnfold, kInterpolate };
// How far Play's unfold goes: to a clearance margin (the pose untangled, and little more), or
// until the energy settles (the paper's behaviour: limbs spread as far as the limits allow).
enum class Reach { kUntangle, kUnfoldFully };
// What the user asked for that may throw work away (needs_confirmation).
enum class Action { kOpen, kReset, kSwitchMode, kQuit };

// A pair of capsules touching or overlapping in the edit pose.
struct TouchingPair {
  int pair = -1;          // index into Body::pairs
  std::string names;      // "LeftForeArm->LeftHand and Spine->Chest"
  double clearance = 0.0; // metres, <= 0
};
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
  // Saves the edit pose and makes `path` the document (title, Save and the recent list follow it).
  Status save_pose(const std::string& path);
  Status export_motion(const std::string& path);
  // Where a save without a dialog (Save and quit, Save in the "lose work?" question) writes: the
  // document itself once it was saved here this session, else NAME_pose.glb beside it (the file
  // opened is never overwritten unasked). Likewise NAME_motion.glb for the motion.
  std::string quick_save_path() const;
  std::string quick_export_path() const;
  const std::vector<std::string>& recent_files() const { return recent_; }
  std::string autosave_path() const;
  bool autosave_available() const;  // an autosave from an earlier session exists
  // Opens the autosave as the document it was made from: path() and the title are the original
  // file's (saving goes there, not into the state folder), marked unsaved.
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

  // --- touching pairs (editor_checks.cc) ---
  // The edit pose's touching pairs, closest first (empty when every pair is clear).
  std::vector<TouchingPair> touching() const;
  // One sentence for the panels: which pair touches and how to get out; "" when none does.
  std::string touching_warning() const;
  // Pushes the touching limbs apart (pass-through drag steps, each pair's limb side moved away
  // from the other capsule) until every pair is clear by a few millimetres: one undo entry.
  // Returns whether the pose is clear afterwards; a message says so when it is not.
  bool separate();
  // Why the last drag step could not move (blocked by a limb, or starting from a touching pose);
  // "" while it moves freely.
  const std::string& drag_note() const { return drag_note_; }

  // --- work that an action would throw away (editor_checks.cc) ---
  // "" when `action` loses nothing; else what it would lose, as a sentence for the question.
  std::string needs_confirmation(Action action) const;
  // A computed motion is on the timeline and was not exported since it was made.
  bool motion_unexported() const;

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

  // --- solving (editor_solve.cc) ---
  SolveMode mode() const { return mode_; }
  // Drops a computed motion, the plots and the stop reason (ask first: needs_confirmation).
  void set_mode(SolveMode mode);
  // Space: plays or pauses the shown motion on the timeline; otherwise as solve().
  void play();
  // Starts a run from the edit pose (or resumes a paused one). Refused, with a message naming
  // the pair, when the pose to start from touches.
  void solve();
  void pause();
  void step();   // one batch, paused
  // Cancels the run, drops a computed motion, the plots and the stop reason, and shows the edit
  // pose again (ask first: needs_confirmation).
  void reset();
  // How far Play goes and the Untangle margin are remembered across sessions (settings.txt in the
  // state folder).
  Reach reach() const { return reach_; }
  void set_reach(Reach reach);
  double untangle_margin_mm() const { return untangle_margin_mm_; }
  void set_untangle_margin_mm(double mm);
  // Unfold only the selected joint and what hangs below it; the rest of the body holds still.
  bool selection_only() const { return selection_only_; }
  void set_selection_only(bool on) { selection_only_ = on; }
  int steps_per_frame() const { return steps_per_frame_; }
  void set_steps_per_frame(int steps);
  // 0: A, 1: B, from the edit pose. Refused (false, with a message naming the pair) when it touches.
  bool set_slot(int slot);
  // The pose of another file of the same character (joints matched by name) into a slot.
  // Refused like set_slot when that pose touches. The slots survive opening another file of the
  // same character.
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
  // Shows clip `index` of the timeline (the file's animations, then a computed motion).
  void show_clip(int index);
  // Left/Right: the motion shown steps `frames` frames (paused); a motion on the timeline but not
  // shown is shown first.
  void step_frames(int frames);
  // Scrubbing: shows the timeline's motion at time t, paused.
  void scrub(double t);

  // --- repair mode (editor_repair.cc): a file's clip made intersection-free (solver/repair.h) ---
  // Where the shown clip's limbs pass through each other, at its frames (empty for a clip
  // without penetration, and for a repaired one that is clean).
  const std::vector<runtime::PenetratingSpan>& shown_spans() const;
  // The shown clip is one of the file's animations, so Repair can run on it.
  bool can_repair() const;
  // Repairs the shown clip on a worker thread (never waits); when it is done, update() puts
  // "NAME (repaired)" on the timeline and shows it with the original as a ghost.
  void start_repair(double margin_mm);
  void cancel_repair();
  bool repairing() const;
  double repair_progress() const;  // 0..1
  struct RepairReport {
    std::string clip;                       // the repaired clip's name on the timeline
    std::vector<runtime::RepairSpan> spans;
    std::vector<std::string> pair_names;    // per span: its pairs, one "A and B" a line
    bool clean = false;
    double min_clearance = 0.0;             // metres
    double seconds = 0.0;                   // how long the repair ran
  };
  // The report of the shown repaired clip; nullptr when the shown clip is not a repair.
  const RepairReport* repair_report() const;

  // Energy and minimum clearance of a pose (the status bar, and the scripted tests).
  double energy_of(const VecX& q, double* min_clearance = nullptr) const;
  // The whole reading: the closest pair and the closest pair a limb can change, with names.
  runtime::PoseReading reading_of(const VecX& q) const;
  std::string pair_name(int pair) const;
  // The selected joint's limb against the rest of the body, in q: {pair, clearance}, or {-1, inf}.
  std::pair<int, double> selected_clearance(const VecX& q) const;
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
  // Puts the character's own animations on the timeline (and shows the first) when it has any.
  void take_file_clips();
  // Cancels the run and forgets its motion, plots and status.
  void drop_run();
  // Refuses (with a message) to use pose q as `what` when it touches; true when it may be used.
  bool clear_for(const VecX& q, const std::string& what);
  runtime::UnfoldGoal unfold_goal() const;
  void take_repair();  // editor_repair.cc: a finished repair onto the timeline
  const VecX* repair_ghost() const;
  Status export_repaired(const std::string& path);
  void load_settings();  // editor_solve.cc
  void save_settings() const;
  // Sets drag_note_ after a drag or turn step from `before` (editor_checks.cc).
  void note_drag(const runtime::DragResult& result, const VecX& before);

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
  bool motion_exported_ = false;  // ... and was exported since
  Reach reach_ = Reach::kUnfoldFully;
  double untangle_margin_mm_ = 20.0;
  bool selection_only_ = false;
  std::string drag_note_;
  bool saved_here_ = false;  // path_ is a file save_pose wrote this session
  double steps_per_second_ = 0.0, rate_clock_ = 0.0, last_fetch_ms_ = 0.0;
  int rate_step_ = 0;
  Timeline timeline_;
  std::unique_ptr<runtime::RepairWorker> repair_;
  int repairing_clip_ = -1;  // the clip the worker is repairing
  std::vector<RepairReport> reports_;
  // shown_spans' cache: the spans of clip spans_clip_ named spans_name_.
  mutable std::vector<runtime::PenetratingSpan> spans_;
  mutable int spans_clip_ = -1;
  mutable std::string spans_name_;
  std::vector<std::string> recent_, messages_;
};

}  // namespace untangle::ui

#include "ui/editor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "ui/editor_document.h"

namespace untangle::ui {

Editor::Editor(std::string state_dir) : state_dir_(std::move(state_dir)) {
  // recent.txt is read by editor_files.cc's remember_recent on first use; load it now.
  remember_recent("");
  load_settings();
}

// The solver thread joins in its destructor, before the document it was built from goes.
Editor::~Editor() {
  repair_.reset();
  solver_.reset();
}

const io::Character& Editor::character() const { return doc_->character; }
const rig::Body& Editor::body() const { return doc_->body; }
const rig::JointFrames& Editor::bind_frames() const { return doc_->bind_frames; }

bool Editor::is_pinned(int joint) const {
  return std::any_of(pins_.begin(), pins_.end(), [&](const rig::Pin& p) { return p.joint == joint; });
}

void Editor::restore(const EditState& state) {
  cancel_run();
  pose_ = state.pose;
  pins_ = state.pins;
  dirty_ = true;
}

void Editor::set_pose(const VecX& q) {
  if (!has_character()) return;
  undo_.push(edit_state());
  cancel_run();
  pose_ = q;
  dirty_ = true;
}

void Editor::toggle_pin(int joint) {
  if (!has_character() || joint < 0 || joint >= character().skeleton.joint_count()) return;
  undo_.push(edit_state());
  cancel_run();
  auto it = std::find_if(pins_.begin(), pins_.end(), [&](const rig::Pin& p) { return p.joint == joint; });
  if (it != pins_.end()) {
    pins_.erase(it);
  } else {
    pins_.push_back({joint, rig::joint_positions(character().skeleton, pose_)[joint]});
  }
  dirty_ = true;
}

void Editor::rotate_selected(int axis, double radians) {
  // While a motion is shown the arrow keys step its frames (the panels): they never edit.
  if (!has_character() || selected_ <= 0 || view_ == View::kMotion) return;
  const int k = 3 * selected_ + axis;
  if (!character().skeleton.is_free(k)) return;
  VecX q = pose_;
  q[k] = std::clamp(q[k] + radians, character().skeleton.lower(k), character().skeleton.upper(k));
  if (q[k] != pose_[k]) set_pose(q);
}

void Editor::begin_drag() {
  if (!has_character() || selected_ <= 0) return;
  cancel_run();
  dragging_ = true;
  drag_start_ = pose_;
}

runtime::DragResult Editor::drag_to(const Vec3& target, bool pass_through, int chain_length) {
  runtime::DragResult result;
  result.pose = pose_;
  if (!dragging_) return result;
  runtime::DragOptions options;
  options.collision_aware = !pass_through;
  options.chain_length = chain_length;
  const VecX before = pose_;
  result = doc_->tools->drag(pose_, selected_, target, pins_, options);
  pose_ = result.pose;
  note_drag(result, before);
  return result;
}

runtime::DragResult Editor::turn_selected(int axis, double radians, bool pass_through) {
  runtime::DragResult result;
  result.pose = pose_;
  if (!dragging_ || axis < 0 || axis > 2) return result;
  runtime::DragOptions options;
  options.collision_aware = !pass_through;
  const VecX before = pose_;
  result = doc_->tools->turn(pose_, 3 * selected_ + axis, radians, options);
  pose_ = result.pose;
  note_drag(result, before);
  return result;
}

void Editor::end_drag() {
  if (!dragging_) return;
  dragging_ = false;
  drag_note_.clear();
  // One undo entry per drag, holding the pose from before it.
  if ((pose_ - drag_start_).norm() > 0.0) {
    undo_.push({drag_start_, pins_});
    dirty_ = true;
  }
}

void Editor::cancel_drag() {
  if (!dragging_) return;
  dragging_ = false;
  pose_ = drag_start_;
}

void Editor::undo() {
  if (auto s = undo_.undo(edit_state())) restore(*s);
}

void Editor::redo() {
  if (auto s = undo_.redo(edit_state())) restore(*s);
}

void Editor::adopt_shown_pose() {
  if (!has_character() || view_ == View::kEdit) return;
  const VecX q = shown_pose();
  set_pose(q);
}

const VecX& Editor::shown_pose() const {
  if (view_ == View::kMotion && !timeline_.empty()) return timeline_.pose();
  if (view_ == View::kSolving && snapshot_.pose.size() == pose_.size()) return snapshot_.pose;
  return pose_;
}

const VecX* Editor::ghost_pose() const {
  if (view_ == View::kSolving && snapshot_.other.size() == pose_.size()) return &snapshot_.other;
  if (view_ == View::kMotion) return repair_ghost();
  return nullptr;
}

void Editor::update(double dt) {
  if (!has_character()) return;
  if (solver_ && view_ == View::kSolving) {
    const int before = snapshot_.step;
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<runtime::Sample> fresh;
    const bool changed = solver_->fetch(snapshot_, fresh);
    last_fetch_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    samples_.insert(samples_.end(), fresh.begin(), fresh.end());
    // Steps per second, smoothed over roughly the last half second of frames.
    rate_step_ += changed ? std::max(0, snapshot_.step - before) : 0;
    rate_clock_ += dt;
    if (rate_clock_ >= 0.1) {
      const double rate = rate_step_ / rate_clock_;
      steps_per_second_ = steps_per_second_ == 0.0 ? rate : 0.7 * steps_per_second_ + 0.3 * rate;
      rate_clock_ = 0.0;
      rate_step_ = 0;
    }
    if (snapshot_.state == runtime::RunState::kFinished && !motion_taken_ && snapshot_.path && snapshot_.path->size() > 1) {
      timeline_.drop_computed();
      timeline_.add_clip({mode_ == SolveMode::kUnfold ? "computed: unfold" : "computed: interpolate",
                          snapshot_.motion && !snapshot_.motion->frames.empty() ? *snapshot_.motion
                                                                                : rig::Motion{30.0, *snapshot_.path},
                          true});
      timeline_.playing = true;
      motion_taken_ = true;
      motion_exported_ = false;
      view_ = View::kMotion;
      steps_per_second_ = 0.0;
    }
  }
  take_repair();
  timeline_.advance(dt);
  since_autosave_ += dt;
  if (dirty_ && since_autosave_ > 20.0) autosave_now();
}

void Editor::show_clip(int index) {
  if (index < 0 || index >= int(timeline_.clips().size())) return;
  if (view_ == View::kSolving) cancel_run();
  timeline_.select(index);
  view_ = View::kMotion;
}

void Editor::step_frames(int frames) {
  if (timeline_.empty()) return;
  if (view_ == View::kSolving) cancel_run();
  if (view_ == View::kEdit) {
    view_ = View::kMotion;
    timeline_.playing = false;
    return;
  }
  timeline_.step(frames);
}

void Editor::scrub(double t) {
  if (timeline_.empty()) return;
  if (view_ == View::kSolving) cancel_run();
  view_ = View::kMotion;
  timeline_.playing = false;
  timeline_.set_time(t);
}

double Editor::energy_of(const VecX& q, double* min_clearance) const {
  if (!has_character()) return 0.0;
  const runtime::PoseReading s = doc_->tools->read(q);
  if (min_clearance) *min_clearance = s.min_clearance;
  return s.energy;
}

runtime::PoseReading Editor::reading_of(const VecX& q) const {
  return has_character() ? doc_->tools->read(q) : runtime::PoseReading{};
}

std::string Editor::pair_name(int pair) const { return has_character() ? doc_->tools->pair_name(pair) : "no pair"; }

std::pair<int, double> Editor::selected_clearance(const VecX& q) const {
  if (!has_character() || selected_ <= 0) return {-1, std::numeric_limits<double>::infinity()};
  return doc_->tools->closest_to(q, selected_);
}

std::vector<double> Editor::clearances_of(const VecX& q) const {
  return has_character() ? doc_->tools->clearances(q) : std::vector<double>{};
}

}  // namespace untangle::ui

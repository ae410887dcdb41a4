// The editor's runs: Play/Pause/Step/Reset, the two modes, how far an unfold goes, the A/B slots.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "ui/editor.h"
#include "ui/editor_document.h"

namespace untangle::ui {

namespace {
// The Untangle margin's range (millimetres): below a tenth of a millimetre any pose is "clear";
// past 200 mm no human body gets there.
constexpr double kMinMarginMm = 0.1, kMaxMarginMm = 200.0;
constexpr const char* kSettings = "settings.txt";
namespace fs = std::filesystem;
}  // namespace

void Editor::set_mode(SolveMode mode) {
  if (mode == mode_) return;
  drop_run();
  mode_ = mode;
}

void Editor::set_reach(Reach reach) {
  if (reach == reach_) return;
  reach_ = reach;
  save_settings();
}

void Editor::set_untangle_margin_mm(double mm) {
  const double clamped = std::clamp(mm, kMinMarginMm, kMaxMarginMm);
  if (clamped == untangle_margin_mm_) return;
  untangle_margin_mm_ = clamped;
  save_settings();
}

// settings.txt: "reach untangle|fully" and "margin_mm X", one a line; anything else is ignored, so
// a damaged file costs the defaults, never a start.
void Editor::load_settings() {
  if (state_dir_.empty()) return;
  std::ifstream in(fs::path(state_dir_) / kSettings);
  for (std::string key, value; in >> key >> value;) {
    if (key == "reach") reach_ = value == "untangle" ? Reach::kUntangle : Reach::kUnfoldFully;
    if (key == "margin_mm") {
      char* end = nullptr;
      const double mm = std::strtod(value.c_str(), &end);
      if (end && *end == 0 && std::isfinite(mm)) untangle_margin_mm_ = std::clamp(mm, kMinMarginMm, kMaxMarginMm);
    }
  }
}

void Editor::save_settings() const {
  if (state_dir_.empty()) return;
  std::error_code ec;
  fs::create_directories(state_dir_, ec);
  std::ofstream(fs::path(state_dir_) / kSettings) << "reach " << (reach_ == Reach::kUntangle ? "untangle" : "fully")
                                                 << "\nmargin_mm " << untangle_margin_mm_ << "\n";
}

bool Editor::running() const {
  return view_ == View::kSolving &&
         (snapshot_.state == runtime::RunState::kRunning || snapshot_.state == runtime::RunState::kPaused);
}

void Editor::play() {
  if (view_ == View::kMotion && !timeline_.empty()) {
    timeline_.playing = !timeline_.playing;
    return;
  }
  solve();
}

void Editor::solve() {
  if (!solver_) return;
  if (view_ == View::kSolving && snapshot_.state == runtime::RunState::kPaused) {
    solver_->resume();
    return;
  }
  if (view_ == View::kSolving && snapshot_.state == runtime::RunState::kRunning) return;
  if (mode_ == SolveMode::kInterpolate && (!has_slot(0) || !has_slot(1))) {
    messages_.push_back("Interpolate needs two poses: set A and B from the current pose first.");
    return;
  }
  if (mode_ == SolveMode::kUnfold && !clear_for(pose_, "Play")) return;
  if (mode_ == SolveMode::kInterpolate && !(clear_for(slots_[0], "Pose A") && clear_for(slots_[1], "Pose B"))) return;
  start_run(/*paused=*/false);
  rate_clock_ = 0.0;
  rate_step_ = 0;
}

runtime::UnfoldGoal Editor::unfold_goal() const {
  runtime::UnfoldGoal goal;
  if (reach_ == Reach::kUntangle) goal.until_clear = untangle_margin_mm_ / 1000.0;
  if (selection_only_ && selected_ > 0) {
    // The selected joint and every joint below it (children come after parents).
    const rig::Skeleton& skeleton = character().skeleton;
    std::vector<bool> below(skeleton.joint_count(), false);
    below[selected_] = true;
    for (int j = selected_ + 1; j < skeleton.joint_count(); ++j) below[j] = below[skeleton.joint(j).parent];
    goal.movable.assign(skeleton.coordinate_count(), false);
    for (int j = 0; j < skeleton.joint_count(); ++j)
      for (int a = 0; a < 3; ++a) goal.movable[3 * j + a] = below[j];
  }
  return goal;
}

void Editor::start_run(bool paused) {
  samples_.clear();
  // Keep the version: fetch only copies what the thread publishes from now on.
  const std::uint64_t version = snapshot_.version;
  snapshot_ = {};
  snapshot_.version = version;
  snapshot_.state = paused ? runtime::RunState::kPaused : runtime::RunState::kRunning;
  motion_taken_ = false;
  timeline_.drop_computed();
  timeline_.playing = false;
  solver_->set_steps_per_batch(steps_per_frame_);
  if (mode_ == SolveMode::kUnfold) {
    solver_->start_unfold(pose_, pins_, paused, unfold_goal());
  } else {
    solver_->start_interpolate(slots_[0], slots_[1], pins_, paused);
  }
  view_ = View::kSolving;
}

void Editor::pause() {
  if (view_ == View::kMotion) timeline_.playing = false;
  else if (solver_ && running()) solver_->pause();
}

void Editor::step() {
  if (!solver_) return;
  if (view_ != View::kSolving || snapshot_.state == runtime::RunState::kFinished ||
      snapshot_.state == runtime::RunState::kFailed) {
    if (mode_ == SolveMode::kInterpolate && (!has_slot(0) || !has_slot(1))) return;
    if (mode_ == SolveMode::kUnfold && !clear_for(pose_, "Step")) return;
    start_run(/*paused=*/true);
  }
  solver_->step_once();
}

void Editor::cancel_run() {
  if (solver_ && view_ == View::kSolving) solver_->reset();
  view_ = View::kEdit;
  timeline_.playing = false;
  steps_per_second_ = 0.0;
}

void Editor::drop_run() {
  if (solver_) solver_->reset();
  cancel_run();
  timeline_.drop_computed();
  motion_taken_ = false;
  samples_.clear();
  const std::uint64_t version = snapshot_.version;
  snapshot_ = {};
  snapshot_.version = version;
}

void Editor::reset() { drop_run(); }

void Editor::set_steps_per_frame(int steps) {
  steps_per_frame_ = std::clamp(steps, 1, 200);
  if (solver_) solver_->set_steps_per_batch(steps_per_frame_);
}

bool Editor::set_slot(int slot) {
  if (!has_character() || slot < 0 || slot > 1) return false;
  if (!clear_for(pose_, slot ? "Set B" : "Set A")) return false;
  slots_[slot] = pose_;
  return true;
}

}  // namespace untangle::ui

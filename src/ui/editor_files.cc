// The editor's files: open, save, export, recent files and the autosave.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "ui/editor.h"
#include "ui/editor_document.h"

namespace untangle::ui {
namespace fs = std::filesystem;

void Editor::install(std::unique_ptr<Document> doc, const std::string& path) {
  // The old solver thread refers to nothing of the old document (it keeps copies), but stop it
  // first anyway: its snapshots belong to the old skeleton.
  solver_.reset();
  doc_ = std::move(doc);
  doc_->body = rig::build_body(doc_->character.skeleton);
  rig::forward_kinematics(doc_->character.skeleton, rig::rest_pose(doc_->character.skeleton), doc_->bind_frames);
  doc_->tools = std::make_unique<runtime::PoseTools>(doc_->character.skeleton, doc_->body);
  solver_ = std::make_unique<runtime::SolverThread>(doc_->character.skeleton, doc_->body);
  solver_->set_steps_per_batch(steps_per_frame_);
  path_ = path;
  pose_ = doc_->character.pose;
  pins_.clear();
  selected_ = -1;
  dragging_ = false;
  undo_.clear();
  slots_[0] = slots_[1] = VecX();
  view_ = View::kEdit;
  snapshot_ = {};
  samples_.clear();
  timeline_.clear();
  dirty_ = false;
}

Status Editor::open(const std::string& path) {
  StatusOr<io::Character> loaded = io::load_character(path);
  if (!loaded.is_ok()) return loaded.status();
  if (loaded->skeleton.joint_count() < 2) return invalid_input(path + ": the skeleton has fewer than two joints.");
  auto doc = std::make_unique<Document>();
  doc->character = std::move(*loaded);
  install(std::move(doc), path);
  remember_recent(path);
  return Status::ok();
}

Status Editor::save_pose(const std::string& path) {
  if (!has_character()) return invalid_input("Nothing is open to save.");
  Status s = io::save_pose(character(), pose_, path);
  if (s.is_ok()) {
    dirty_ = false;
    remember_recent(path);
  }
  return s;
}

Status Editor::export_motion(const std::string& path) {
  if (!has_character()) return invalid_input("Nothing is open to export.");
  if (timeline_.empty()) return invalid_input("There is no motion to export yet: press Play and let the run finish.");
  return io::save_motion(character(), timeline_.motion(),
                         mode_ == SolveMode::kUnfold ? "unfold" : "interpolate", path);
}

Status Editor::set_slot_from_file(int slot, const std::string& path) {
  if (!has_character() || slot < 0 || slot > 1) return invalid_input("Open a character before loading a pose into a slot.");
  StatusOr<io::Character> other = io::load_character(path);
  if (!other.is_ok()) return other.status();
  StatusOr<VecX> q = io::match_pose(character(), *other);
  if (!q.is_ok()) return q.status();
  slots_[slot] = *q;
  return Status::ok();
}

std::string Editor::autosave_path() const {
  return state_dir_.empty() ? std::string() : (fs::path(state_dir_) / "autosave.glb").string();
}

bool Editor::autosave_available() const {
  std::error_code ec;
  return !state_dir_.empty() && fs::exists(autosave_path(), ec);
}

void Editor::autosave_now() {
  since_autosave_ = 0.0;
  if (state_dir_.empty() || !has_character()) return;
  std::error_code ec;
  fs::create_directories(state_dir_, ec);
  // save_pose is atomic (written beside, then renamed): a crash mid-save keeps the last autosave.
  Status s = io::save_pose(character(), pose_, autosave_path());
  if (!s.is_ok()) messages_.push_back("Autosave failed: " + s.message());
}

Status Editor::restore_autosave() {
  const std::string original = path_;
  Status s = open(autosave_path());
  if (!s.is_ok()) return s;
  dirty_ = true;  // the restored work is not saved anywhere the user chose
  return s;
}

void Editor::discard_autosave() {
  std::error_code ec;
  if (!state_dir_.empty()) fs::remove(autosave_path(), ec);
}

void Editor::remember_recent(const std::string& path) {
  if (state_dir_.empty()) return;
  const fs::path list = fs::path(state_dir_) / "recent.txt";
  if (recent_.empty()) {
    std::ifstream in(list);
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) recent_.push_back(line);
  }
  if (path.empty() || path == autosave_path()) return;
  const std::string absolute = fs::absolute(path).lexically_normal().string();
  recent_.erase(std::remove(recent_.begin(), recent_.end(), absolute), recent_.end());
  recent_.insert(recent_.begin(), absolute);
  if (recent_.size() > 8) recent_.resize(8);
  std::error_code ec;
  fs::create_directories(state_dir_, ec);
  std::ofstream out(list);
  for (const std::string& p : recent_) out << p << "\n";
}

std::string Editor::window_title() const {
  if (!has_character()) return "Untangle";
  return std::filesystem::path(path_).filename().string() + (dirty_ ? "*" : "") + " - Untangle";
}

}  // namespace untangle::ui

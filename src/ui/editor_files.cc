// The editor's files: open, save, export, recent files and the autosave.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "ui/editor.h"
#include "ui/editor_document.h"

namespace untangle::ui {
namespace fs = std::filesystem;

namespace {

// The autosave's note of the file it was made from (one line), beside autosave.glb.
constexpr const char* kAutosaveSource = "autosave_source.txt";

// A pose of `from` means the same on `to`: one character, joints in the same order.
bool same_coordinates(const io::Character& from, const io::Character& to) {
  if (!io::check_same_character(from, to).is_ok()) return false;
  if (from.skeleton.joint_count() != to.skeleton.joint_count()) return false;
  for (int j = 0; j < from.skeleton.joint_count(); ++j)
    if (from.skeleton.joint(j).name != to.skeleton.joint(j).name) return false;
  return true;
}

}  // namespace

void Editor::install(std::unique_ptr<Document> doc, const std::string& path) {
  // A and B survive a file of the same character: poses from several files can be interpolated.
  const bool keep_slots = doc_ && same_coordinates(doc_->character, doc->character);
  // The old solver thread refers to nothing of the old document (it keeps copies), but stop it
  // first anyway: its snapshots belong to the old skeleton.
  solver_.reset();
  doc_ = std::move(doc);
  doc_->body = rig::build_body(doc_->character.skeleton);
  rig::forward_kinematics(doc_->character.skeleton, rig::rest_pose(doc_->character.skeleton), doc_->bind_frames);
  doc_->tools = std::make_unique<runtime::PoseTools>(doc_->character.skeleton, doc_->body);
  solver_ = std::make_unique<runtime::SolverThread>(doc_->character.skeleton, doc_->body);
  solver_->set_steps_per_batch(steps_per_frame_);
  repair_ = std::make_unique<runtime::RepairWorker>(doc_->character.skeleton, doc_->body);
  repairing_clip_ = -1;
  reports_.clear();
  spans_clip_ = -1;
  path_ = path;
  pose_ = doc_->character.pose;
  pins_.clear();
  selected_ = -1;
  dragging_ = false;
  undo_.clear();
  if (!keep_slots) slots_[0] = slots_[1] = VecX();
  view_ = View::kEdit;
  snapshot_ = {};
  samples_.clear();
  timeline_.clear();
  motion_taken_ = motion_exported_ = false;
  drag_note_.clear();
  dirty_ = false;
  saved_here_ = false;
  take_file_clips();
}

void Editor::take_file_clips() {
  std::vector<Clip> clips;
  const std::vector<io::NamedAnimation>& animations = doc_->character.animations;
  for (size_t i = 0; i < animations.size(); ++i) {
    rig::Motion m = sample_keys(doc_->character.skeleton, animations[i].keys, rig::Motion{}.fps);
    if (m.frames.empty()) continue;
    clips.push_back({animations[i].name.empty() ? "animation" : animations[i].name, std::move(m), false});
    clips.back().animation = int(i);
  }
  if (clips.empty()) return;
  timeline_.set_clips(std::move(clips));
  view_ = View::kMotion;  // a motion file opens on its first clip, paused at frame 0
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
    path_ = path;  // Save As: the saved file is the document now
    saved_here_ = true;
    dirty_ = false;
    remember_recent(path);
  }
  return s;
}

Status Editor::export_motion(const std::string& path) {
  if (!has_character()) return invalid_input("Nothing is open to export.");
  if (timeline_.empty()) return invalid_input("There is no motion to export yet: press Play and let the run finish.");
  if (const Clip& shown = timeline_.clips()[timeline_.current()]; shown.ghost_of >= 0) return export_repaired(path);
  Status s = io::save_motion(character(), timeline_.motion(),
                             mode_ == SolveMode::kUnfold ? "unfold" : "interpolate", path);
  if (s.is_ok() && timeline_.computed()) motion_exported_ = true;
  return s;
}

Status Editor::set_slot_from_file(int slot, const std::string& path) {
  if (!has_character() || slot < 0 || slot > 1) return invalid_input("Open a character before loading a pose into a slot.");
  StatusOr<io::Character> other = io::load_character(path);
  if (!other.is_ok()) return other.status();
  StatusOr<VecX> q = io::match_pose(character(), *other);
  if (!q.is_ok()) return q.status();
  const std::vector<int> touching = doc_->tools->touching_pairs(*q);
  if (!touching.empty())
    return invalid_input(path + ": " + doc_->tools->pair_name(touching.front()) +
                         " touch in this pose; " + (slot ? "B" : "A") + " needs a pose whose limbs are clear.");
  slots_[slot] = *q;
  return Status::ok();
}

namespace {
// "dir/name.glb" with its extension replaced by `suffix` ("dir/name_pose.glb").
std::string with_suffix(const std::string& path, const char* suffix) {
  const fs::path p(path);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}
}  // namespace

std::string Editor::quick_save_path() const { return saved_here_ ? path_ : with_suffix(path_, "_pose.glb"); }
std::string Editor::quick_export_path() const { return with_suffix(path_, "_motion.glb"); }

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
  if (!s.is_ok()) {
    messages_.push_back("Autosave failed: " + s.message());
    return;
  }
  // Which file the work belongs to, so a restore can give it back its name.
  std::ofstream(fs::path(state_dir_) / kAutosaveSource) << fs::absolute(path_).lexically_normal().string() << "\n";
}

Status Editor::restore_autosave() {
  std::string original;
  std::getline(std::ifstream(fs::path(state_dir_) / kAutosaveSource), original);
  Status s = open(autosave_path());
  if (!s.is_ok()) return s;
  if (!original.empty()) path_ = original;
  dirty_ = true;  // the restored work is not saved anywhere the user chose
  return s;
}

void Editor::discard_autosave() {
  std::error_code ec;
  if (state_dir_.empty()) return;
  fs::remove(autosave_path(), ec);
  fs::remove(fs::path(state_dir_) / kAutosaveSource, ec);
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

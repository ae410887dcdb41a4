// What the editor tells the user before it is too late: touching pairs in the edit pose (and why
// a drag cannot move), and the work an action would throw away.
#include "ui/editor.h"
#include "ui/editor_document.h"

namespace untangle::ui {

namespace {
// How to get out of a touching pose: the ways the editor offers.
constexpr const char* kWayOut =
    "Undo (Ctrl+Z), drag the limb away with Ctrl held (Ctrl-drag passes through), or turn it out with a ring";
}  // namespace

std::vector<TouchingPair> Editor::touching() const {
  std::vector<TouchingPair> out;
  if (!has_character()) return out;
  const std::vector<double> c = doc_->tools->clearances(pose_);
  for (int pair : doc_->tools->touching_pairs(pose_)) out.push_back({pair, doc_->tools->pair_name(pair), c[pair]});
  return out;
}

std::string Editor::touching_warning() const {
  const std::vector<TouchingPair> pairs = touching();
  if (pairs.empty()) return "";
  std::string text = pairs.front().names + " touch";
  if (pairs.size() > 1) text += " (and " + std::to_string(pairs.size() - 1) + " more pair" + (pairs.size() > 2 ? "s" : "") + ")";
  return text + ": the solver cannot start from this pose. " + kWayOut + ".";
}

bool Editor::clear_for(const VecX& q, const std::string& what) {
  if (!has_character()) return false;
  const std::vector<int> pairs = doc_->tools->touching_pairs(q);
  if (pairs.empty()) return true;
  messages_.push_back(what + " needs a pose whose limbs do not touch, but " + doc_->tools->pair_name(pairs.front()) +
                      " touch. " + kWayOut + ".");
  return false;
}

void Editor::note_drag(const runtime::DragResult& result, const VecX& before) {
  drag_note_.clear();
  const bool moved = (result.pose - before).norm() > 0.0;
  if (moved && !result.blocked) return;
  const runtime::PoseReading r = doc_->tools->read(pose_);
  const std::string pair = doc_->tools->pair_name(r.closest_pair);
  if (!moved && r.min_clearance <= runtime::kTouching) {
    drag_note_ = "cannot move: " + pair + " already touch, and a collision-aware drag never goes deeper. "
                 "Hold Ctrl to pass through, or undo.";
  } else if (result.blocked) {
    drag_note_ = "a limb is in the way: " + pair + " (Ctrl passes through)";
  }
}

bool Editor::motion_unexported() const {
  for (const Clip& c : timeline_.clips())
    if (c.computed) return !motion_exported_;
  return false;
}

std::string Editor::needs_confirmation(Action action) const {
  if (!has_character()) return "";
  const std::string motion = motion_unexported() ? "The computed motion has not been exported." : "";
  const std::string edits = dirty_ ? "The pose has edits that are not saved." : "";
  if (action == Action::kReset || action == Action::kSwitchMode) return motion;
  return edits.empty() ? motion : motion.empty() ? edits : edits + " " + motion;
}

}  // namespace untangle::ui

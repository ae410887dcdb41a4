// What the editor tells the user before it is too late: touching pairs in the edit pose (and why
// a drag cannot move), and the work an action would throw away.
#include "ui/editor.h"
#include "ui/editor_document.h"

#include "rig/segment_distance.h"

namespace untangle::ui {

namespace {
// How to get out of a touching pose: the ways the editor offers.
constexpr const char* kWayOut =
    "Separate, Undo (Ctrl+Z), drag the limb away with Ctrl held (Ctrl-drag passes through), or turn it out "
    "with a ring";
// Separate leaves every pair at least this clear (metres): a certified step from there moves freely.
constexpr double kSeparateMargin = 0.003;
constexpr int kSeparateRounds = 40;

int depth(const rig::Skeleton& skeleton, int j) {
  int d = 0;
  for (; j > 0; j = skeleton.joint(j).parent) ++d;
  return d;
}
}  // namespace

bool Editor::separate() {
  if (!has_character() || view_ != View::kEdit) return false;
  const rig::Skeleton& skeleton = character().skeleton;
  const VecX before = pose_;
  runtime::DragOptions options;
  options.collision_aware = false;
  rig::JointFrames frames;
  std::vector<int> pairs = doc_->tools->touching_pairs(pose_, kSeparateMargin);
  for (int round = 0; round < kSeparateRounds && !pairs.empty(); ++round) {
    const rig::SegmentPair& p = body().pairs[pairs.front()];
    rig::forward_kinematics(skeleton, pose_, frames);
    const rig::Segment &a = body().segments[p.a], &b = body().segments[p.b];
    const rig::ClosestPoints cp = rig::closest_points(rig::segment_start(frames, a), rig::segment_end(frames, a),
                                                      rig::segment_start(frames, b), rig::segment_end(frames, b));
    // Move the limb side (the deeper segment) by what is missing, away from the other capsule.
    auto handle = [](const rig::Segment& s) { return s.child >= 0 ? s.child : s.joint; };
    const bool move_a = depth(skeleton, handle(a)) >= depth(skeleton, handle(b));
    const int joint = handle(move_a ? a : b);
    Vec3 away = move_a ? cp.on1 - cp.on2 : cp.on2 - cp.on1;
    away = away.norm() > 1e-9 ? away.normalized() : Vec3::UnitZ();
    const double missing = kSeparateMargin - doc_->tools->clearances(pose_)[pairs.front()];
    pose_ = doc_->tools->drag(pose_, joint, frames.position[joint] + (missing + kSeparateMargin) * away, pins_, options).pose;
    pairs = doc_->tools->touching_pairs(pose_, kSeparateMargin);
  }
  if ((pose_ - before).norm() > 0.0) {
    undo_.push({before, pins_});
    dirty_ = true;
  }
  if (!pairs.empty()) {
    messages_.push_back("Separate could not clear " + doc_->tools->pair_name(pairs.front()) +
                        " (joint limits or pins hold them together): undo, or Ctrl-drag them apart by hand.");
  }
  return pairs.empty();
}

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

// Repair mode: the shown clip's penetrating spans, repair on a worker (runtime/clip_repair.h),
// the repaired clip beside its original (a ghost) with its per-span report, and its export.
#include <algorithm>
#include <utility>

#include "ui/editor.h"
#include "ui/editor_document.h"

namespace untangle::ui {

namespace {
constexpr double kMetresPerMillimetre = 0.001;
const char* const kRepairedSuffix = " (repaired)";
}  // namespace

const std::vector<runtime::PenetratingSpan>& Editor::shown_spans() const {
  static const std::vector<runtime::PenetratingSpan> kNone;
  if (!has_character() || timeline_.empty()) return kNone;
  const Clip& clip = timeline_.clips()[timeline_.current()];
  if (spans_clip_ != timeline_.current() || spans_name_ != clip.name) {
    spans_ = runtime::penetrating_spans(doc_->character.skeleton, doc_->body, clip.motion.frames, clip.motion.fps);
    spans_clip_ = timeline_.current();
    spans_name_ = clip.name;
  }
  return spans_;
}

bool Editor::can_repair() const {
  if (!has_character() || timeline_.empty()) return false;
  const Clip& clip = timeline_.clips()[timeline_.current()];
  return clip.animation >= 0 && clip.animation < int(doc_->character.animations.size()) && clip.ghost_of < 0;
}

void Editor::start_repair(double margin_mm) {
  if (!can_repair()) {
    messages_.push_back("Repair works on one of the file's animations: show it on the timeline first.");
    return;
  }
  if (view_ == View::kSolving) cancel_run();
  const Clip& clip = timeline_.clips()[timeline_.current()];
  runtime::RepairOptions options;
  options.margin = std::max(0.0, margin_mm) * kMetresPerMillimetre;
  repairing_clip_ = timeline_.current();
  repair_->start(doc_->character.animations[clip.animation].keys, options);
}

void Editor::cancel_repair() {
  if (repair_) repair_->cancel();
}

bool Editor::repairing() const { return repair_ && repair_->running(); }

double Editor::repair_progress() const { return repair_ ? repair_->progress() : 0.0; }

void Editor::take_repair() {
  runtime::RepairOutcome out;
  if (!repair_ || !repair_->fetch(out)) return;
  const int original = repairing_clip_;
  repairing_clip_ = -1;
  if (!out.error.empty()) {
    messages_.push_back(out.error);
    return;
  }
  if (original < 0 || original >= int(timeline_.clips().size())) return;  // the clip went meanwhile
  const Clip& from = timeline_.clips()[original];
  Clip repaired{from.name + kRepairedSuffix,
                sample_keys(doc_->character.skeleton, out.result.motion, from.motion.fps), true};
  repaired.animation = from.animation;
  repaired.ghost_of = original;
  repaired.keys = out.result.motion;
  RepairReport report{repaired.name, out.result.spans, {}, out.result.clean, out.result.min_clearance, out.seconds};
  for (const runtime::RepairSpan& span : report.spans) {
    std::string names;
    for (int p : span.pairs) names += (names.empty() ? "" : "\n") + runtime::pair_label(doc_->body, p);
    report.pair_names.push_back(names);
  }
  // A second repair of the same clip replaces the first.
  reports_.erase(std::remove_if(reports_.begin(), reports_.end(), [&](const RepairReport& r) { return r.clip == report.clip; }),
                 reports_.end());
  reports_.push_back(std::move(report));
  timeline_.remove_named(repaired.name);
  timeline_.add_clip(std::move(repaired));
  motion_exported_ = false;
  view_ = View::kMotion;
  if (!out.result.clean) messages_.push_back("Repair could not clear every span: the report says which.");
}

const Editor::RepairReport* Editor::repair_report() const {
  if (timeline_.empty()) return nullptr;
  const Clip& clip = timeline_.clips()[timeline_.current()];
  if (clip.ghost_of < 0) return nullptr;
  for (const RepairReport& r : reports_)
    if (r.clip == clip.name) return &r;
  return nullptr;
}

const VecX* Editor::repair_ghost() const {
  if (timeline_.empty()) return nullptr;
  const Clip& clip = timeline_.clips()[timeline_.current()];
  if (clip.ghost_of < 0 || clip.ghost_of >= int(timeline_.clips().size())) return nullptr;
  const std::vector<VecX>& frames = timeline_.clips()[clip.ghost_of].motion.frames;
  if (frames.empty()) return nullptr;
  return &frames[std::min<size_t>(timeline_.frame(), frames.size() - 1)];
}

// The file with the original animation's rotations replaced by the repaired keys, under its own
// name (io::save_animations): what `untangle-cli repair` writes.
Status Editor::export_repaired(const std::string& path) {
  const Clip& clip = timeline_.clips()[timeline_.current()];
  const io::NamedAnimation& original = doc_->character.animations.at(clip.animation);
  Status s = io::save_animations(character(), {{original.name, clip.keys}}, path);
  if (s.is_ok()) motion_exported_ = true;
  return s;
}

}  // namespace untangle::ui

// untangle-cli repair: the closest intersection-free version of a clip (solver/repair.h), written
// under the clip's own name with every other channel and animation of the file kept.
#include <cmath>
#include <sstream>

#include "cli/commands.h"
#include "cli/motion_output.h"
#include "cli/report.h"
#include "solver/repair.h"

namespace untangle::cli {

namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;
// The report gives rates in rad/s to this step: a still clip's back-and-forth is 1e-13, not news.
constexpr double kShownRate = 0.001;

double shown_rate(double rad_s) { return std::round(rad_s / kShownRate) * kShownRate; }

// The clips to repair: --animation NAME, --all, or the file's only one.
StatusOr<std::vector<const io::NamedAnimation*>> chosen_clips(const io::Character& character, const Options& options) {
  const std::string& path = options.inputs[0];
  const std::vector<io::NamedAnimation>& all = character.animations;
  if (all.empty()) return invalid_input(path + ": the file has no animation to repair");
  std::vector<const io::NamedAnimation*> out;
  std::string names;
  for (const io::NamedAnimation& a : all) names += (names.empty() ? "'" : ", '") + a.name + "'";
  if (!options.animation.empty()) {
    for (const io::NamedAnimation& a : all)
      if (a.name == options.animation) out.push_back(&a);
    if (out.empty()) return invalid_input(path + ": no animation '" + options.animation + "' (it has " + names + ")");
    return out;
  }
  if (all.size() > 1 && !options.all_animations)
    return invalid_input(path + ": the file has " + std::to_string(all.size()) + " animations (" + names +
                         "): choose one with --animation NAME, or --all");
  for (const io::NamedAnimation& a : all) out.push_back(&a);
  return out;
}

StatusOr<std::vector<int>> pinned_joints(const io::Character& character, const Options& options) {
  std::vector<int> joints;
  for (const std::string& name : options.pins) {
    const int j = character.skeleton.find(name);
    if (j < 0) return invalid_input(options.inputs[0] + ": no joint '" + name + "' to pin");
    joints.push_back(j);
  }
  return joints;
}

std::vector<std::string> pair_names(const rig::Body& body, const std::vector<int>& pairs) {
  std::vector<std::string> names;
  for (const int p : pairs) names.push_back(pair_name(body, p));
  return names;
}

// One clip's spans, into the JSON summary and the human report.
void describe_clip(const rig::Body& body, const std::string& name, const solver::RepairResult& r, Summary& json,
                   std::ostringstream& human) {
  Summary clip;
  clip.set("name", name);
  clip.set("clean", r.clean);
  clip.set("min_clearance", r.min_clearance);
  if (r.spans.empty()) human << "  '" << name << "': already intersection-free; nothing changed\n";
  for (const solver::RepairSpan& span : r.spans) {
    Summary item;
    item.set("begin", span.begin);
    item.set("end", span.end);
    item.set("pairs", pair_names(body, span.pairs));
    item.set("keys_changed", span.keys_changed);
    item.set("max_joint_change_deg", span.max_joint_change * kDegreesPerRadian);
    item.set("max_displacement_mm", span.max_displacement * 1000.0);
    item.set("fixed", span.fixed);
    item.set("rerouted", span.rerouted);
    item.set("sharpest_corner_before", span.smoothness_before.sharpest_corner);
    item.set("sharpest_corner_after", span.smoothness_after.sharpest_corner);
    item.set("jitter_before", span.smoothness_before.jitter);
    item.set("jitter_after", span.smoothness_after.jitter);
    item.set("back_and_forth_before", span.smoothness_before.back_and_forth);
    item.set("back_and_forth_after", span.smoothness_after.back_and_forth);
    clip.append("spans", item);
    human << "  '" << name << "' " << span.begin << "-" << span.end << " s: ";
    const std::vector<std::string> names = pair_names(body, span.pairs);
    for (size_t i = 0; i < names.size(); ++i) human << (i ? ", " : "") << names[i];
    human << "; " << span.keys_changed << " keys changed, largest joint change " << span.max_joint_change * kDegreesPerRadian
          << " deg, largest move " << span.max_displacement * 1000.0 << " mm, sharpest corner "
          << shown_rate(span.smoothness_before.sharpest_corner) << " -> " << shown_rate(span.smoothness_after.sharpest_corner)
          << " rad/s, jitter " << span.smoothness_before.jitter << " -> " << span.smoothness_after.jitter
          << ", back-and-forth " << shown_rate(span.smoothness_before.back_and_forth) << " -> "
          << shown_rate(span.smoothness_after.back_and_forth) << " rad/s"
          << (span.rerouted ? " (rerouted)" : "") << (span.fixed ? "" : " — NOT FIXED") << "\n";
  }
  json.append("animations", clip);
}

}  // namespace

int run_repair(const Options& options) {
  if (options.inputs.size() != 1) return report_error(invalid_input("repair takes one clip; see untangle-cli --help"), options.json);
  if (options.output.empty())
    return report_error(invalid_input("repair: say where to write the repaired clip with -o FILE"), options.json);
  StatusOr<LoadedPose> loaded = load_pose(options.inputs[0], options, io::kCapsulesOnly);
  if (!loaded.is_ok()) return report_error(loaded.status(), options.json);
  const io::Character& character = loaded->character;
  auto clips = chosen_clips(character, options);
  if (!clips.is_ok()) return report_error(clips.status(), options.json);
  auto pins = pinned_joints(character, options);
  if (!pins.is_ok()) return report_error(pins.status(), options.json);

  solver::RepairOptions repair;
  repair.margin = options.margin_mm / 1000.0;
  repair.pins = *pins;
  Summary s;
  s.set("command", std::string("repair"));
  std::ostringstream human;
  std::vector<io::NamedAnimation> repaired;
  bool clean = true;
  for (const io::NamedAnimation* clip : *clips) {
    solver::RepairResult r = solver::repair_clip(character.skeleton, loaded->body, clip->keys, repair);
    describe_clip(loaded->body, clip->name, r, s, human);
    clean = clean && r.clean;
    repaired.push_back({clip->name, std::move(r.motion)});
  }
  if (!clean) {
    s.set("ok", false);
    std::ostringstream m;
    m << options.inputs[0] << ": repair could not clear every span by " << options.margin_mm
      << " mm (planted feet and pins are held; --pin fewer joints or a smaller --margin may help); nothing was written\n"
      << human.str();
    s.set("error", m.str());
    std::fprintf(stderr, "untangle-cli: %s", m.str().c_str());
    return report(s, m.str(), options.json, kExitSolverFailed);
  }
  if (Status w = io::save_animations(character, repaired, options.output, kOutputDurability); !w.is_ok())
    return report_error(w, options.json);
  s.set("ok", true);
  s.set("output", options.output);
  std::ostringstream out;
  out << "repaired " << options.inputs[0] << " -> " << options.output << " (every instant clear by "
      << options.margin_mm << " mm)\n" << human.str();
  std::string text = out.str();
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return report(s, text, options.json, kExitOk);
}

}  // namespace untangle::cli

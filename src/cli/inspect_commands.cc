// untangle-cli verify and info.
#include <chrono>
#include <cstdio>
#include <sstream>

#include "cli/commands.h"
#include "cli/motion_output.h"
#include "cli/report.h"
#include "solver/certify.h"
#include "rig/skin_coverage.h"
#include "solver/energy.h"

namespace untangle::cli {

namespace {
StatusOr<LoadedPose> load_one_input(const Options& options, const io::LoadParts& parts) {
  if (options.inputs.size() != 1) return invalid_input(options.command + " takes one file; see untangle-cli --help");
  return load_pose(options.inputs[0], options, parts);
}

// A check that ran out of its budget decided nothing: the motion is neither clean nor shown to
// penetrate, so it is no pass (exit 3, a budget), and the sentence says where and how to go on.
int report_undecided(const Options& options, const rig::Body& body, const io::NamedAnimation& animation,
                     const solver::MotionCheck& check, Summary& s) {
  std::ostringstream m;
  m << options.inputs[0] << ": animation '" << animation.name << "' could not be certified between t = " << check.stop_t0
    << " and " << check.stop_t1 << " s, where " << pair_name(body, check.contact_pair) << " come within "
    << check.min_clearance * 1000.0 << " mm: verify ";
  if (check.stop == solver::CheckStop::kStopped) {
    m << time_limit_words(options);
  } else if (check.stop == solver::CheckStop::kBudget) {
    m << "stopped at its budget of " << options.verify_budget
      << " poses between two keys (--verify-budget N raises it)";
  } else {
    m << "stopped at its floor: a sub-interval of 2^-30 of the key interval still grazes";
  }
  m << "; neither clean nor a penetration";
  s.set("ok", false);
  s.set("decided", false);
  s.set("animation", animation.name);
  s.set("time", check.stop_t0);
  s.set("segments", pair_name(body, check.contact_pair));
  s.set("error", m.str());
  std::fprintf(stderr, "untangle-cli: %s\n", m.str().c_str());
  return report(s, m.str(), options.json, kExitSolverFailed);
}
}  // namespace

int run_verify(const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  StatusOr<LoadedPose> loaded = load_one_input(options, io::kCapsulesOnly);
  if (!loaded.is_ok()) return report_error(loaded.status(), options.json);
  const std::string& path = options.inputs[0];
  const io::Character* character = &loaded->character;
  const rig::Skeleton& skeleton = character->skeleton;
  const rig::Body& body = loaded->body;
  const solver::MotionChecker checker(skeleton, body);

  Summary s;
  s.set("command", std::string("verify"));
  s.set("animations", static_cast<int>(character->animations.size()));
  double least = solver::RepulsiveEnergy(skeleton, body).evaluate(character->pose).min_clearance;
  int instants = 1;
  std::ostringstream human;
  solver::CheckBudget budget;
  budget.poses_per_interval = options.verify_budget;
  budget.keep_going = within_time_limit(options, start);
  for (const io::NamedAnimation& animation : character->animations) {
    const solver::MotionCheck check = checker.check_keyed(animation.keys, 0.0, budget);
    instants += check.checked_instants;
    if (!check.decided()) {
      s.set("checked_instants", instants);
      return report_undecided(options, body, animation, check, s);
    }
    least = std::min(least, check.min_clearance);
    if (!check.intersection_free) {
      human << path << ": animation '" << animation.name << "' penetrates at t = " << check.first_contact_time
            << " s: " << pair_name(body, check.contact_pair) << " touch or pass through each other";
      s.set("ok", false);
      s.set("intersection_free", false);
      s.set("animation", animation.name);
      s.set("time", check.first_contact_time);
      s.set("segments", pair_name(body, check.contact_pair));
      s.set("checked_instants", instants);
      return report(s, human.str(), options.json, kExitPenetration);
    }
  }
  if (least <= 0.0) {
    human << path << ": the pose itself has capsules touching or overlapping (" << least * 1000.0 << " mm)";
    s.set("ok", false);
    s.set("intersection_free", false);
    return report(s, human.str(), options.json, kExitPenetration);
  }
  s.set("ok", true);
  s.set("intersection_free", true);
  s.set("min_clearance", least);
  s.set("checked_instants", instants);
  human << path << ": intersection-free at every instant of " << character->animations.size()
        << " animation(s); min clearance " << least * 1000.0 << " mm (" << instants << " instants evaluated)";
  return report(s, human.str(), options.json, kExitOk);
}

int run_info(const Options& options) {
  StatusOr<LoadedPose> loaded = load_one_input(options, {});  // info measures the skin's coverage
  if (!loaded.is_ok()) return report_error(loaded.status(), options.json);
  const std::string& path = options.inputs[0];
  const io::Character* character = &loaded->character;
  const rig::Skeleton& skeleton = character->skeleton;
  const rig::Body& body = loaded->body;
  const solver::EnergySample e = solver::RepulsiveEnergy(skeleton, body).evaluate(character->pose);

  std::ostringstream human;
  human << path << "\n  joints: " << skeleton.joint_count() << " (root " << skeleton.joint(0).name << ", "
        << skeleton.free_count() << " free coordinates)\n  capsules: " << body.segments.size() << "\n";
  int fitted = 0;
  const auto flag = [](const std::vector<bool>& flags, int j) { return j >= 0 && j < static_cast<int>(flags.size()) && flags[j]; };
  for (const rig::Segment& seg : body.segments) {
    const bool was_fitted = seg.child >= 0 ? flag(character->radius_fitted, seg.child) : flag(character->tip_fitted, seg.joint);
    fitted += was_fitted ? 1 : 0;
    human << "    " << seg.name << "  radius " << seg.radius * 1000.0 << " mm" << (was_fitted ? " (fitted)" : "")
          << "\n";
  }
  for (const rig::SkippedBone& skipped : body.skipped) human << "    skipped " << skipped.name << ": " << skipped.reason << "\n";
  const rig::SkinCoverage cover = rig::skin_coverage(skeleton, body, character->skin);
  if (cover.vertices > 0)
    human << "  skin coverage: " << 100.0 * cover.outside_fraction << "% of " << cover.vertices
          << " skin vertices more than " << rig::kCoverageSlack * 1000.0 << " mm outside every capsule; median distance "
          << cover.median_distance * 1000.0 << " mm from the capsule surfaces\n";
  human << "  pairs: " << body.pairs.size() << " (" << body.rest_overlap_pairs << " left out as overlapping or within "
        << rig::kRestNearMiss * 1000.0 << " mm at rest: one body, not two limbs; " << body.extremity_pairs
        << " as inside one hand or foot; pairs sharing a joint never count)\n"
        << "  energy: " << e.energy << "\n  min clearance: " << e.min_clearance * 1000.0 << " mm between "
        << pair_name(body, e.closest_pair) << "\n  animations: " << character->animations.size();
  if (!character->limit_report.empty()) {
    human << "\n  joint limits:";
    for (const std::string& line : character->limit_report) human << "\n    " << line;
  } else {
    int limited = 0;
    for (const rig::Joint& j : skeleton.joints()) limited += j.has_limits ? 1 : 0;
    human << "\n  joint limits: " << limited << " of " << skeleton.joint_count()
          << " joints carry extras.limits_deg from the file; the others are free";
  }
  for (const std::string& note : character->notes) human << "\n  note: " << note;

  Summary s;
  s.set("command", std::string("info"));
  s.set("ok", true);
  s.set("joints", skeleton.joint_count());
  s.set("capsules", static_cast<int>(body.segments.size()));
  s.set("fitted_capsules", fitted);
  s.set("skipped_bones", static_cast<int>(body.skipped.size()));
  s.set("pairs", static_cast<int>(body.pairs.size()));
  s.set("rest_pairs_left_out", body.rest_overlap_pairs);
  if (cover.vertices > 0) {
    s.set("skin_outside_fraction", cover.outside_fraction);
    s.set("skin_median_distance", cover.median_distance);
  }
  s.set("extremity_pairs_left_out", body.extremity_pairs);
  s.set("energy", e.energy);
  s.set("min_clearance", e.min_clearance);
  s.set("closest_pair", pair_name(body, e.closest_pair));
  s.set("animations", static_cast<int>(character->animations.size()));
  return report(s, human.str(), options.json, kExitOk);
}

}  // namespace untangle::cli

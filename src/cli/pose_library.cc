#include "cli/pose_library.h"

#include <sstream>

#include "rig/forward_kinematics.h"
#include "solver/certify.h"
#include "solver/energy.h"

namespace untangle::cli {

namespace {

constexpr double kMaxStep = 0.01;  // radians per walk step (joint-coordinate norm)

// Walks from q toward target; returns the fraction of the distance covered. Near contact the
// part of each step that would raise the energy is taken out, so limbs slide along each other
// (over, under, around) instead of stopping at the first touch; the walk ends on the target, at
// the margin, or when it stops getting closer.
double walk(const rig::Skeleton& skeleton, const solver::RepulsiveEnergy& energy, const solver::ClearanceBound& bound,
            VecX& q, const VecX& target, double margin, bool slide) {
  auto remaining = [&](const VecX& from) {
    VecX d = target - from;
    for (int k = 0; k < d.size(); ++k)
      if (!skeleton.is_free(k)) d[k] = 0.0;
    return d;
  };
  const double start = remaining(q).norm();
  if (start < 1e-9) return 1.0;
  std::vector<double> clearances;
  VecX gradient;
  double best = start;
  int since_best = 0;
  for (int iteration = 0; iteration < 20000 && since_best < 300; ++iteration) {
    const VecX d = remaining(q);
    const double left = d.norm();
    if (left < 1e-6) break;
    const solver::EnergySample e = energy.evaluate_with_gradient(q, gradient, &clearances);
    VecX step = d * std::min(1.0, kMaxStep / left);
    const double along = gradient.dot(step), g2 = gradient.squaredNorm();
    if (slide && e.min_clearance < 4.0 * margin && along > 0.0 && g2 > 0.0) step -= along / g2 * gradient;
    if (step.norm() < 1e-7) break;
    const double s = solver::certified_fraction(bound, skeleton, clearances, step, 0.5);
    // Within limits: a slid step may point outside them (the target itself is inside).
    const VecX next = rig::clamp_to_limits(skeleton, q + s * step);
    if (energy.evaluate(next).min_clearance < margin || (next - q).norm() < 1e-8) break;
    q = next;
    const double now = remaining(q).norm();
    if (now < best - 1e-4) {
      best = now;
      since_best = 0;
    } else {
      ++since_best;
    }
  }
  return 1.0 - remaining(q).norm() / start;
}

}  // namespace

bool slerp_to_rest_penetrates(const rig::Skeleton& skeleton, const rig::Body& body, const VecX& q,
                              double* contact_time) {
  rig::Motion motion;
  motion.fps = 1.0;
  motion.frames = {q, rig::rest_pose(skeleton)};
  const solver::MotionCheck check = solver::check_keyed_motion(skeleton, body, rig::keyed_from_motion(skeleton, motion));
  if (contact_time) *contact_time = check.first_contact_time;
  return !check.intersection_free;
}

StatusOr<MadePose> make_pose(const rig::Skeleton& skeleton, const rig::Body& body, const PoseRecipe& recipe,
                             double margin) {
  const solver::RepulsiveEnergy energy(skeleton, body);
  const solver::ClearanceBound bound(skeleton, body);
  MadePose made;
  made.name = recipe.name;
  made.q = rig::rest_pose(skeleton);
  VecX target = made.q;
  for (size_t k = 0; k < recipe.stages.size(); ++k) {
    for (const PoseKey& key : recipe.stages[k]) {
      const int j = skeleton.find(key.joint);
      if (j < 0) return invalid_input("pose '" + recipe.name + "' names joint '" + key.joint + "', which the character lacks");
      target.segment<3>(3 * j) = Vec3(key.x, key.y, key.z) * kDegToRad;
    }
    target = rig::clamp_to_limits(skeleton, target);
    made.stage_progress.push_back(walk(skeleton, energy, bound, made.q, target, margin, recipe.slide[k]));
    made.stage_closest_pair.push_back(energy.evaluate(made.q).closest_pair);
  }
  made.min_clearance = energy.evaluate(made.q).min_clearance;
  made.tangled = slerp_to_rest_penetrates(skeleton, body, made.q, &made.slerp_contact_time);
  return made;
}

StatusOr<std::vector<PoseRecipe>> parse_pose_script(const std::string& text, const std::string& path) {
  std::vector<PoseRecipe> recipes;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const std::string where = path + ":" + std::to_string(number) + ": ";
    std::istringstream words(line.substr(0, line.find('#')));
    std::string word;
    if (!(words >> word)) continue;
    if (word == "pose") {
      PoseRecipe recipe;
      if (!(words >> recipe.name)) return invalid_input(where + "a pose needs a name");
      std::getline(words >> std::ws, recipe.description);
      recipes.push_back(recipe);
    } else if (word == "stage" || word == "slide") {
      if (recipes.empty()) return invalid_input(where + "a stage before any pose");
      std::vector<PoseKey> stage;
      PoseKey key;
      while (words >> key.joint) {
        if (!(words >> key.x >> key.y >> key.z)) return invalid_input(where + "joint '" + key.joint + "' needs X Y Z in degrees");
        stage.push_back(key);
      }
      if (stage.empty()) return invalid_input(where + "an empty stage");
      recipes.back().stages.push_back(stage);
      recipes.back().slide.push_back(word == "slide");
    } else {
      return invalid_input(where + "expected 'pose', 'stage' or 'slide', not '" + word + "'");
    }
  }
  for (const PoseRecipe& r : recipes)
    if (r.stages.empty()) return invalid_input(path + ": pose '" + r.name + "' has no stage");
  return recipes;
}

}  // namespace untangle::cli

// untangle-cli make-poses CHARACTER.glb SCRIPT.txt -o DIR: walks every pose of the script on the
// character and writes the tangled ones as DIR/NAME.glb.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/make_commands.h"
#include "cli/motion_output.h"
#include "cli/pose_library.h"
#include "cli/report.h"

namespace untangle::cli {

int run_make_poses(const Options& options) {
  if (options.inputs.size() != 2 || options.output.empty())
    return report_error(invalid_input("make-poses takes CHARACTER.glb SCRIPT.txt -o DIR; see untangle-cli --help"),
                        options.json);
  StatusOr<LoadedPose> loaded = load_pose(options.inputs[0], options, io::kCapsulesOnly);
  if (!loaded.is_ok()) return report_error(loaded.status(), options.json);
  std::ifstream in(options.inputs[1]);
  if (!in) return report_error(Status(StatusCode::kNotFound, options.inputs[1] + ": cannot be read"), options.json);
  std::stringstream text;
  text << in.rdbuf();
  auto recipes = parse_pose_script(text.str(), options.inputs[1]);
  if (!recipes.is_ok()) return report_error(recipes.status(), options.json);
  std::error_code ec;
  std::filesystem::create_directories(options.output, ec);

  const rig::Skeleton& skeleton = loaded->character.skeleton;
  std::ostringstream human;
  int written = 0, failed = 0;
  std::string failures;
  for (const PoseRecipe& recipe : *recipes) {
    auto made = make_pose(skeleton, loaded->body, recipe);
    if (!made.is_ok()) return report_error(made.status(), options.json);
    human << recipe.name << ": clearance " << made->min_clearance * 1000.0 << " mm, stages";
    for (size_t k = 0; k < made->stage_progress.size(); ++k) {
      human << " " << static_cast<int>(made->stage_progress[k] * 100.0 + 0.5) << "%";
      if (made->stage_progress[k] < 0.999) human << " (" << pair_name(loaded->body, made->stage_closest_pair[k]) << ")";
    }
    if (!made->tangled || made->min_clearance <= 0.003) {
      human << ", " << (made->tangled ? "TOO CLOSE (clearance 3 mm or less)" : "NOT TANGLED (slerp to rest is clear)") << ", not written\n";
      ++failed;
      failures += (failures.empty() ? "" : ",") + recipe.name;
      continue;
    }
    human << ", slerp to rest penetrates at u = " << made->slerp_contact_time << "\n";
    const std::string out = (std::filesystem::path(options.output) / (recipe.name + ".glb")).string();
    if (Status s = io::save_pose(loaded->character, made->q, out, kOutputDurability); !s.is_ok()) return report_error(s, options.json);
    ++written;
  }
  Summary s;
  s.set("command", std::string("make-poses"));
  s.set("ok", failed == 0);
  s.set("written", written);
  s.set("not_tangled", failed);
  s.set("failures", failures);
  human << written << " poses written to " << options.output << ", " << failed << " not tangled";
  return report(s, human.str(), options.json, failed == 0 ? kExitOk : kExitSolverFailed);
}

}  // namespace untangle::cli

// untangle-cli import-bvh: a motion-capture take as a character with capsules and the take as its
// animation (io/bvh_import.h), read back after writing so that the report states what every other
// command will see (capsules and pairs as the loader builds them).
#include <optional>
#include <sstream>

#include "cli/commands.h"
#include "cli/report.h"
#include "io/bvh_import.h"
#include "rig/body.h"

namespace untangle::cli {

int run_import_bvh(const Options& options) {
  if (options.inputs.size() != 1 || options.output.empty())
    return report_error(invalid_input("import-bvh takes one TAKE.bvh and -o CHARACTER.glb; see untangle-cli --help"),
                        options.json);
  const std::string& path = options.inputs[0];
  auto take = io::read_bvh(path);
  if (!take.is_ok()) return report_error(take.status(), options.json);
  io::BvhImportOptions import_options;
  import_options.scale = options.scale;
  import_options.radius_scale = options.radius_scale;
  std::optional<StatusOr<io::Character>> like;
  if (!options.like.empty()) {
    like.emplace(io::load_character(options.like));
    if (!like->is_ok()) return report_error(like->status(), options.json);
    import_options.like = &**like;
  }
  auto imported = io::import_bvh(*take, import_options);
  if (!imported.is_ok()) return report_error(imported.status(), options.json);
  const std::string animation = imported->model.name;
  if (Status s = io::save_bvh_import(*imported, animation, options.output, kOutputDurability); !s.is_ok()) return report_error(s, options.json);
  auto written = io::load_character(options.output);
  if (!written.is_ok()) return report_error(written.status(), options.json);
  const rig::Body body = rig::build_body(written->skeleton);

  Summary s;
  s.set("command", std::string("import-bvh"));
  s.set("ok", true);
  s.set("joints", written->skeleton.joint_count());
  s.set("capsules", static_cast<int>(body.segments.size()));
  s.set("pairs", static_cast<int>(body.pairs.size()));
  s.set("frames", take->frame_count);
  s.set("frame_time", take->frame_time);
  s.set("scale", imported->scale);
  s.set("unit", imported->unit);
  s.set("height", imported->height);
  s.set("animation", animation);
  s.set("radii_from_like", imported->radii_from_like);
  s.set("notes", imported->notes);
  std::ostringstream human;
  human << options.output << ": " << written->skeleton.joint_count() << " joints, " << body.segments.size()
        << " capsules, " << body.pairs.size() << " pairs; animation '" << animation << "' of " << take->frame_count
        << " frames at " << 1.0 / take->frame_time << " fps; units: " << imported->unit << " (" << imported->scale
        << " m each, the body " << imported->height << " m tall)";
  if (!options.like.empty()) human << "; " << imported->radii_from_like << " radii from " << options.like;
  for (const std::string& note : imported->notes) human << "\n  note: " << note;
  return report(s, human.str(), options.json, kExitOk);
}

}  // namespace untangle::cli

// untangle-cli export-vtk MOTION.glb -o DIR: every frame's capsules and skinned surface as VTK XML
// polydata plus a .pvd time series, for studying a motion in ParaView.
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cli/mesh_commands.h"
#include "cli/motion_output.h"
#include "cli/report.h"
#include "mesh/vtk_export.h"
#include "rig/forward_kinematics.h"
#include "rig/skinning.h"
#include "solver/energy.h"

namespace untangle::cli {

namespace {

// Poses at every key of the first animation, or the file's own pose when it has none.
std::vector<std::pair<double, VecX>> frames_of(const io::Character& character) {
  std::vector<std::pair<double, VecX>> frames;
  if (character.animations.empty()) return {{0.0, character.pose}};
  // The newest animation: a motion Untangle wrote keeps the input's own animations before its own.
  const rig::KeyedMotion& keys = character.animations.back().keys;
  for (size_t k = 0; k < keys.times.size(); ++k) {
    VecX q(character.skeleton.coordinate_count());
    for (int j = 0; j < character.skeleton.joint_count(); ++j)
      q.segment<3>(3 * j) = rig::coordinates_from_local_rotation(character.skeleton.joint(j), keys.rotation[k][j]);
    frames.emplace_back(keys.times[k], q);
  }
  return frames;
}

std::string numbered(const char* stem, size_t k) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%04zu.vtp", stem, k);
  return name;
}

}  // namespace

int run_export_vtk(const Options& options) {
  if (options.inputs.size() != 1 || options.output.empty())
    return report_error(invalid_input("export-vtk takes one motion file and -o DIR; see untangle-cli --help"), options.json);
  StatusOr<LoadedPose> loaded = load_pose(options.inputs[0], options);
  if (!loaded.is_ok()) return report_error(loaded.status(), options.json);
  const io::Character& character = loaded->character;
  const std::filesystem::path dir(options.output);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return report_error(io_error(options.output + ": cannot create the folder: " + ec.message()), options.json);

  const solver::RepulsiveEnergy energy(character.skeleton, loaded->body);
  std::vector<mesh::SeriesEntry> series;
  const auto frames = frames_of(character);
  for (size_t k = 0; k < frames.size(); ++k) {
    const auto& [time, q] = frames[k];
    const solver::EnergySample e = energy.evaluate(q);
    const mesh::FrameFields fields{time, e.energy, e.min_clearance};
    const std::string capsules = numbered("capsules", k);
    Status s = mesh::write_vtp((dir / capsules).string(), mesh::capsule_surface(loaded->body, energy.frames()), fields);
    if (!s.is_ok()) return report_error(s, options.json);
    series.push_back({time, 0, capsules});
    if (!character.skin.empty()) {
      const std::string surface = numbered("surface", k);
      mesh::TriangleSurface skinned{rig::skin_vertices(character.skeleton, character.skin, q), character.skin.triangles};
      s = mesh::write_vtp((dir / surface).string(), skinned, fields);
      if (!s.is_ok()) return report_error(s, options.json);
      series.push_back({time, 1, surface});
    }
  }
  const Status s = mesh::write_pvd((dir / "motion.pvd").string(), series);
  if (!s.is_ok()) return report_error(s, options.json);

  Summary summary;
  summary.set("command", std::string("export-vtk"));
  summary.set("ok", true);
  summary.set("frames", static_cast<int>(frames.size()));
  summary.set("files", static_cast<int>(series.size()) + 1);
  std::ostringstream human;
  human << "wrote " << frames.size() << " frames (" << series.size() << " .vtp files) and " << (dir / "motion.pvd").string();
  return report(summary, human.str(), options.json, kExitOk);
}

}  // namespace untangle::cli

// export-vtk end to end: a written motion becomes one capsule and one skinned-surface .vtp per
// frame, with the frame's energy and clearance, listed in motion.pvd.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/cli_runner.h"
#include "io/character.h"
#include "io/glb_edit.h"
#include "mesh/vtk_export.h"
#include "rig/forward_kinematics.h"
#include "solver/energy.h"

namespace untangle::test {
namespace {

TEST(ExportVtk, EveryFrameBecomesCapsulesAndSurfaceWithItsEnergy) {
  const std::string dir = make_temp_dir("export-vtk");
  ASSERT_EQ(run_cli("unfold " + bench("unfold/pose_006.glb") + " -o " + dir + "/m.glb").exit_code, 0);
  const CliRun run = run_cli("export-vtk " + dir + "/m.glb -o " + dir + "/vtk --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const int frames = run.summary["frames"].get<int>();
  StatusOr<io::Character> motion = io::load_character(dir + "/m.glb");
  ASSERT_TRUE(motion.is_ok());
  ASSERT_EQ(frames, static_cast<int>(motion->animations[0].keys.times.size()));

  const std::string pvd = read_text(dir + "/vtk/motion.pvd");
  EXPECT_NE(pvd.find("capsules_0000.vtp"), std::string::npos);
  EXPECT_NE(pvd.find("surface_0000.vtp"), std::string::npos);

  // The first frame is the input pose: its fields match a fresh evaluation (keys are stored as
  // float quaternions, hence the micrometre tolerance).
  const rig::Body body = rig::build_body(motion->skeleton);
  const solver::EnergySample e = solver::RepulsiveEnergy(motion->skeleton, body).evaluate(motion->pose);
  auto first = mesh::read_vtp(dir + "/vtk/capsules_0000.vtp");
  ASSERT_TRUE(first.is_ok()) << first.status().message();
  EXPECT_NEAR(first->second.energy, e.energy, 1e-6 * e.energy);
  EXPECT_NEAR(first->second.min_clearance, e.min_clearance, 1e-6);
  EXPECT_GT(first->first.triangles.size(), 100u * body.segments.size());
  auto surface = mesh::read_vtp(dir + "/vtk/surface_0000.vtp");
  ASSERT_TRUE(surface.is_ok());
  EXPECT_EQ(surface->first.points.size(), motion->skin.positions.size());
  auto last = mesh::read_vtp(dir + "/vtk/" + [&] {
    char name[32];
    std::snprintf(name, sizeof name, "capsules_%04d.vtp", frames - 1);
    return std::string(name);
  }());
  ASSERT_TRUE(last.is_ok());
  EXPECT_LT(last->second.energy, first->second.energy);
  EXPECT_GT(last->second.time, 0.0);
}

TEST(ExportVtk, MissingMotionIsNamed) {
  const CliRun run = run_cli("export-vtk /nonexistent/m.glb -o /tmp/untangle-never");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("/nonexistent/m.glb"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists("/tmp/untangle-never"));
}

}  // namespace
}  // namespace untangle::test

// untangle-cli: the whole job without a window. See usage() in options.cc.
#include "cli/command_line.h"
#include "cli/commands.h"
#include "cli/make_commands.h"
#include "cli/mesh_helper.h"
#include "cli/report.h"
#include "core/process_memory.h"

int main(int argc, char** argv) {
  using namespace untangle::cli;
  if (answered_help(argc, argv)) return kExitOk;
  untangle::keep_freed_memory();
  // Handed to untangle-cli-mesh (mesh_helper.h), so that this binary links no mesh library.
  const auto hand_over = [argv](const Options& options) { return exec_mesh_helper(argv, options.json); };
  const std::vector<Command> commands = {
      {"unfold", run_unfold},         {"interpolate", run_interpolate}, {"verify", run_verify},
      {"info", run_info},             {"repair", run_repair},           {"import-bvh", run_import_bvh},
      {"export-vtk", hand_over},      {"make-character", hand_over},    {"make-poses", run_make_poses}};
  return run_command_line(argc, argv, commands);
}

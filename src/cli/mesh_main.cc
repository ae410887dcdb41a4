// untangle-cli-mesh: the commands of untangle-cli that need VTK or OpenMesh. untangle-cli execs it
// for them (cli/mesh_helper.h); it speaks as untangle-cli, so the user sees one program.
#include "cli/command_line.h"
#include "cli/mesh_commands.h"
#include "cli/report.h"
#include "core/process_memory.h"

int main(int argc, char** argv) {
  using namespace untangle::cli;
  if (answered_help(argc, argv)) return kExitOk;
  untangle::keep_freed_memory();
  return run_command_line(argc, argv, {{"export-vtk", run_export_vtk}, {"make-character", run_make_character}});
}

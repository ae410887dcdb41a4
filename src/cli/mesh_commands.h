#pragma once
// The subcommands that need the mesh libraries (VTK, OpenMesh): they run in untangle-cli-mesh
// (cli/mesh_helper.h). Each returns the process exit code (report.h).
#include "cli/options.h"

namespace untangle::cli {

int run_export_vtk(const Options& options);      // export-vtk MOTION.glb -o DIR
int run_make_character(const Options& options);  // make-character -o FILE

}  // namespace untangle::cli

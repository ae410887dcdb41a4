#pragma once
// The subcommands of untangle-cli that run in it (export-vtk and make-character run in
// untangle-cli-mesh: mesh_commands.h). Each returns the process exit code (report.h).
#include "cli/options.h"

namespace untangle::cli {

int run_unfold(const Options& options);
int run_interpolate(const Options& options);
int run_verify(const Options& options);
int run_info(const Options& options);
int run_repair(const Options& options);
int run_import_bvh(const Options& options);  // import-bvh TAKE.bvh -o CHARACTER.glb

}  // namespace untangle::cli

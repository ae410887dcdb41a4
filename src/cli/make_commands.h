#pragma once
// The subcommand that generates the library of tangled poses (make-character, which generates the
// default character, needs the mesh libraries: mesh_commands.h).
#include "cli/options.h"

namespace untangle::cli {

int run_make_poses(const Options& options);      // make-poses CHARACTER.glb -o DIR

}  // namespace untangle::cli

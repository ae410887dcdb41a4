#pragma once
// Subcommands that generate assets: the default character and the library of tangled poses.
#include "cli/options.h"

namespace untangle::cli {

int run_make_character(const Options& options);  // make-character -o FILE
int run_make_poses(const Options& options);      // make-poses CHARACTER.glb -o DIR

}  // namespace untangle::cli

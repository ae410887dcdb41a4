#pragma once
// The commands that need VTK or OpenMesh (export-vtk, make-character) run in a second program,
// untangle-cli-mesh, which sits next to untangle-cli: that way the solve and inspect commands (and
// --help) start without loading, relocating and initialising those libraries. untangle-cli hands
// such a command over by exec, so the user sees one program: the same arguments, output and exit
// code as if it had run the command itself.
#include <string>

namespace untangle::cli {

constexpr const char* kMeshHelperName = "untangle-cli-mesh";

// Replaces this process with untangle-cli-mesh from this program's own directory, passing argv on
// unchanged. Returns only if that fails: it then reports why (as JSON too with `json`) and returns
// exit code 2.
int exec_mesh_helper(char** argv, bool json);

}  // namespace untangle::cli

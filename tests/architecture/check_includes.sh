#!/usr/bin/env bash
# Keeps the module map honest (README.md, "Module map"): each module may include only the modules
# below it, and heavy or platform headers stay where they belong. Prints every violation; exit 1
# if there is any.
set -u
src="${1:?usage: check_includes.sh SRC_DIR}"
status=0

# forbid PATH REGEX WHY: no file of src/PATH (a module's directory or one file) may have an #include
# line matching REGEX.
forbid() {
  local module="$1" pattern="$2" why="$3"
  local hits
  hits=$(grep -rnE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($pattern)" "$src/$module" 2>/dev/null)
  if [ -n "$hits" ]; then
    echo "src/$module must not include $why:"
    echo "$hits" | sed 's/^/  /'
    status=1
  fi
}

upper_than_rig='solver/|runtime/|mesh/|io/|render/|ui/|app/|cli/'
platform='GL/|GLFW/|imgui|backends/|OpenMesh/|vtk|tiny_gltf'

forbid core "rig/|$upper_than_rig|$platform|thread>" "other modules, GL, ImGui, mesh libraries or threads"
forbid rig "$upper_than_rig|$platform|thread>" "modules above it, GL, ImGui, tinygltf, mesh libraries or threads"
forbid solver "runtime/|mesh/|io/|render/|ui/|app/|cli/|$platform|thread>|chrono>" \
  "modules above it, GL, ImGui, mesh libraries, threads or the wall clock"
forbid mesh "solver/|runtime/|io/|render/|ui/|app/|cli/|GL/|GLFW/|imgui|tiny_gltf" "the solver, modules above it, GL or ImGui"
forbid io "solver/|runtime/|render/|ui/|app/|cli/|GL/|GLFW/|imgui|vtk|OpenMesh/" "the solver, modules above it, GL, ImGui or VTK"
forbid runtime "mesh/|io/|render/|ui/|app/|cli/|$platform" "modules above it, GL, ImGui or file formats"
forbid render "solver/|runtime/|ui/|app/|cli/|GLFW/|imgui|backends/|vtk|OpenMesh/" "the solver, UI, GLFW or ImGui"
forbid ui "solver/|app/|cli/|GL/|GLFW/|backends/|vtk|OpenMesh/|tiny_gltf" \
  "the solver (it goes through runtime: the solver thread and runtime/pose_tools.h), the app, GL or file-format libraries"
forbid cli "ui/|app/|runtime/|GLFW/|imgui|backends/" "the editor, GLFW or ImGui"

# Loading a character must not load a mesh library: io, and the light half of mesh it reads through
# (untangle_mesh: capsule fitting, capsule skins, the character model), stay plain Eigen; only
# untangle_mesh_gen (character generation, VTK exports) and the two commands of untangle-cli-mesh
# see it (src/cli/mesh_helper.h).
mesh_gen_headers='mesh/(body_surface|default_character|humanoid|skin_weights|vtk_export)\.h'
forbid io "$mesh_gen_headers" "character generation (untangle_mesh_gen: VTK and OpenMesh)"
for light in capsule_fit.h capsule_fit.cc capsule_fit_area.cc capsule_mesh.h capsule_mesh.cc character_model.h character_model.cc; do
  forbid "mesh/$light" "OpenMesh/|vtk|$mesh_gen_headers" "OpenMesh, VTK or character generation (it is in untangle_mesh, which io links)"
done
for f in "$src"/cli/*; do
  case "${f##*/}" in export_vtk_command.cc|make_character_command.cc|mesh_main.cc) continue ;; esac
  forbid "cli/${f##*/}" "$mesh_gen_headers" "character generation or VTK exports (those commands run in untangle-cli-mesh)"
done

# Heavy headers never in headers (one TU per heavy header keeps two-core builds fast); tinygltf
# only in io's private headers.
for h in $(find "$src" -name '*.h'); do
  case "$h" in
    "$src"/io/document.h|"$src"/io/accessor.h|"$src"/io/node_transform.h|"$src"/io/references.h|"$src"/io/buffer_pack.h|\
    "$src"/io/read_parts.h) continue ;;
  esac
  hits=$(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"](vtk|OpenMesh/|tiny_gltf|nlohmann/)' "$h")
  if [ -n "$hits" ]; then
    echo "${h#$src/} is a header and must not include VTK, OpenMesh, tinygltf or nlohmann-json:"
    echo "$hits" | sed 's/^/  /'
    status=1
  fi
done

# OMPL (and the Boost headers it brings) in one translation unit only: the benchmark's peer planner.
hits=$(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"](ompl/|boost/)' "$src" | grep -v "^$src/bench/rrt_peer.cc:")
if [ -n "$hits" ]; then
  echo "only src/bench/rrt_peer.cc may include OMPL or Boost:"
  echo "$hits" | sed 's/^/  /'
  status=1
fi

[ $status -eq 0 ] && echo "module includes follow the map"
exit $status

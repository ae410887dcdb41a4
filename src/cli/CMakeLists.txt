# The commands of untangle-cli that need no mesh library: they read and write glTF (io) and solve.
add_library(untangle_cli_commands STATIC
  command_line.cc
  import_bvh_command.cc
  inspect_commands.cc
  make_poses_command.cc
  mesh_helper.cc
  motion_output.cc
  options.cc
  pose_library.cc
  repair_command.cc
  report.cc
  solve_commands.cc)
target_link_libraries(untangle_cli_commands PUBLIC untangle_io untangle_solver PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(untangle_cli_commands PRIVATE ${UNTANGLE_WARNINGS})

# The commands that need VTK and OpenMesh (untangle_mesh_gen): export-vtk and make-character.
add_library(untangle_cli_mesh_commands STATIC
  export_vtk_command.cc
  make_character_command.cc)
target_link_libraries(untangle_cli_mesh_commands PUBLIC untangle_cli_commands untangle_mesh_gen)
target_compile_options(untangle_cli_mesh_commands PRIVATE ${UNTANGLE_WARNINGS})

# Two programs, one command line: untangle-cli execs untangle-cli-mesh (from its own directory) for
# the mesh commands, so that it starts without loading VTK or OpenMesh (mesh_helper.h). Building
# untangle-cli builds both. --as-needed keeps a library off the NEEDED list unless a symbol of it
# is used.
add_executable(untangle-cli main.cc)
target_link_libraries(untangle-cli PRIVATE untangle_cli_commands)
target_link_options(untangle-cli PRIVATE LINKER:--as-needed)
# untangle-cli carries the parts of the C++ runtime it uses, so that a command does not map and
# relocate all of libstdc++.so (2 MB, a few hundred of its own relocations) to start: 2.4 against
# 3.0 ms for --help and 13.8 against 14.6 ms for a bench interpolate on the project's VM. It loads no
# other C++ library (untangle-cli-mesh, which loads VTK, is another process), so no object sees two
# copies of the runtime. Not under the sanitizers, whose runtimes expect the shared one.
if(NOT UNTANGLE_SANITIZE)
  target_link_options(untangle-cli PRIVATE -static-libstdc++ -static-libgcc)
endif()
add_executable(untangle-cli-mesh mesh_main.cc)
target_link_libraries(untangle-cli-mesh PRIVATE untangle_cli_mesh_commands)
target_link_options(untangle-cli-mesh PRIVATE LINKER:--as-needed)
set_target_properties(untangle-cli untangle-cli-mesh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(untangle-cli untangle-cli-mesh)

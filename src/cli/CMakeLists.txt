add_library(untangle_cli_commands STATIC
  export_vtk_command.cc
  import_bvh_command.cc
  inspect_commands.cc
  make_character_command.cc
  make_poses_command.cc
  motion_output.cc
  options.cc
  pose_library.cc
  repair_command.cc
  report.cc
  solve_commands.cc)
target_link_libraries(untangle_cli_commands PUBLIC untangle_io untangle_solver untangle_mesh_gen PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(untangle_cli_commands PRIVATE ${UNTANGLE_WARNINGS})

add_executable(untangle-cli main.cc)
target_link_libraries(untangle-cli PRIVATE untangle_cli_commands)
set_target_properties(untangle-cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

include(GoogleTest)

# One executable per module keeps link time low on two cores; one <name>_test.cc per source file.
# SERIAL: the module's timing checks judge the frame loop, not the machine, so its tests run with
# no other test beside them.
function(untangle_test_module name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    UNTANGLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    UNTANGLE_BENCH_DIR="${PROJECT_SOURCE_DIR}/../shared/bench")
  if(ARG_SERIAL)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                         PROPERTIES RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_library(untangle_test_support STATIC support/test_rig.cc support/humanoid_rig.cc)
target_include_directories(untangle_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(untangle_test_support PUBLIC untangle_solver)

# Characters shaped like real exporters' (tests/support/real_rigs.h), for the asset and CLI tests.
add_library(untangle_real_rigs STATIC support/real_rigs.cc)
target_include_directories(untangle_real_rigs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(untangle_real_rigs PUBLIC untangle_mesh_gen untangle_io GTest::gtest)


untangle_test_module(core_tests
  SOURCES core/process_memory_test.cc
  LIBS untangle_rig)

untangle_test_module(rig_tests
  SOURCES rig/body_test.cc rig/euler_test.cc rig/forward_kinematics_test.cc rig/human_limits_test.cc
          rig/humanoid_names_test.cc rig/segment_distance_test.cc rig/up_axis_test.cc
  LIBS untangle_rig untangle_test_support)

untangle_test_module(solver_tests
  SOURCES solver/broad_phase_test.cc solver/certify_test.cc solver/clip_smoothness_test.cc
          solver/constraints_test.cc solver/energy_test.cc solver/interpolate_test.cc
          solver/pair_lanes_test.cc
          solver/interpolation_route_test.cc solver/path_metrics_test.cc solver/pose_drag_test.cc solver/repair_test.cc
          solver/output_motion_test.cc solver/separate_test.cc solver/smooth_test.cc solver/unfold_test.cc
  LIBS untangle_solver untangle_test_support untangle_io)

# --- io (glTF) tests: block owned by the io work ---
untangle_test_module(mesh_tests
  SOURCES mesh/capsule_fit_test.cc mesh/skin_weld_test.cc
  LIBS untangle_mesh)

# nlohmann-json only for the test helper that edits glTF files (glb_edit.cc); io's own use stays private.
untangle_test_module(io_tests
  SOURCES io/glb_edit.cc io/accessor_errors_test.cc io/animation_read_test.cc io/atomic_file_test.cc io/character_read_test.cc io/document_read_test.cc io/json_scan_test.cc io/load_errors_test.cc io/carried_parts_test.cc
          io/gltf_write_test.cc io/animation_write_test.cc io/match_pose_test.cc io/validator_test.cc
  LIBS untangle_io nlohmann_json::nlohmann_json)
# The export tests run the Khronos validator (tests/tools, installed by third_party/install-deps.sh);
# an empty NODE_PROGRAM makes them skip.
target_compile_definitions(io_tests PRIVATE
  NODE_PROGRAM="${NODE_PROGRAM}"
  UNTANGLE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tests/tools")
target_include_directories(io_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/validator_run.h

# End to end through the built untangle-cli on the real benchmark (../shared/bench).
untangle_test_module(cli_tests
  SOURCES cli/cli_runner.cc cli/export_vtk_test.cc cli/inspect_commands_test.cc cli/solve_commands_test.cc
          cli/real_rig_cli_test.cc cli/hostile_input_cli_test.cc cli/limits_cli_test.cc
          cli/output_faults_cli_test.cc cli/repair_cli_test.cc cli/real_rig_repair_test.cc cli/mesh_helper_test.cc io/glb_edit.cc
  LIBS untangle_io untangle_solver untangle_mesh_gen untangle_real_rigs nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE UNTANGLE_CLI="$<TARGET_FILE:untangle-cli>")
target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(cli_tests untangle-cli)

# --- render tests ---
untangle_test_module(render_tests
  SOURCES render/scene_renderer_test.cc
  LIBS untangle_render untangle_io)

# --- runtime tests (also run under the thread sanitizer: cmake --preset tsan) ---
untangle_test_module(runtime_tests SERIAL
  SOURCES runtime/solver_thread_test.cc runtime/pose_tools_test.cc runtime/clip_repair_test.cc
  LIBS untangle_runtime untangle_test_support untangle_io)

# --- editor logic (src/ui), no window ---
untangle_test_module(ui_tests
  SOURCES ui/editor_test.cc ui/picking_test.cc ui/rotate_gizmo_test.cc ui/file_browser_test.cc ui/plot_axes_test.cc
          ui/timeline_test.cc ui/editor_checks_test.cc ui/editor_open_test.cc ui/editor_repair_test.cc io/glb_edit.cc
  LIBS untangle_ui untangle_test_support untangle_io nlohmann_json::nlohmann_json)
target_include_directories(ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# --- editor rendering: the skinned mesh against tests/golden (OSMesa) ---
untangle_test_module(render_skin_tests
  SOURCES render/skin_renderer_test.cc
  LIBS untangle_render untangle_io)

# --- characters and assets (issue 4): the generated character, the pose library, the generating CLI ---
untangle_test_module(asset_tests
  SOURCES assets/character_asset_test.cc assets/pose_library_test.cc assets/shaped_character_test.cc
          assets/real_rig_test.cc io/glb_edit.cc
  LIBS untangle_mesh_gen untangle_io untangle_solver untangle_real_rigs nlohmann_json::nlohmann_json)
target_include_directories(asset_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(asset_tests PRIVATE
  NODE_PROGRAM="${NODE_PROGRAM}"
  UNTANGLE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tests/tools")
untangle_test_module(asset_cli_tests
  SOURCES cli/cli_runner.cc cli/pose_library_cli_test.cc io/glb_edit.cc
  LIBS untangle_io nlohmann_json::nlohmann_json)
target_compile_definitions(asset_cli_tests PRIVATE UNTANGLE_CLI="$<TARGET_FILE:untangle-cli>")
target_include_directories(asset_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(asset_cli_tests untangle-cli)

# --- the editor headless: scripted ImGui input, and the frame loop never waiting on the solver ---
untangle_test_module(app_tests SERIAL
  SOURCES app/scripted_ui_test.cc app/event_script_test.cc
  LIBS untangle_app)
# The built editor driven by --events scripts (the issue's done-when flows).
untangle_test_module(app_flow_tests
  SOURCES app/scripted_flows_test.cc
  LIBS untangle_io untangle_solver nlohmann_json::nlohmann_json)
target_compile_definitions(app_flow_tests PRIVATE UNTANGLE_EDITOR="$<TARGET_FILE:untangle>")
add_dependencies(app_flow_tests untangle)


# --- the benchmark's peer planner (src/bench/rrt_peer.*, OMPL's RRT-Connect) on one real pair,
# in process and as the command untangle-bench --peers times (untangle-bench-rrt) ---
untangle_test_module(bench_tests
  SOURCES bench/rrt_peer_test.cc
  LIBS untangle_rrt_peer untangle_io)
target_compile_definitions(bench_tests PRIVATE UNTANGLE_BENCH_RRT="$<TARGET_FILE:untangle-bench-rrt>")
add_dependencies(bench_tests untangle-bench-rrt)

# --- the module map: includes that would point up or leak heavy headers fail this test ---
add_test(NAME ModuleMap.IncludesFollowTheMap
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_includes.sh ${PROJECT_SOURCE_DIR}/src)

# --- BVH import (src/io/bvh_*): the reader, the import, and import-bvh end to end on a take the
# project writes (tests/support/bvh_take.h) ---
untangle_test_module(bvh_tests
  SOURCES support/bvh_take.cc io/bvh_read_test.cc io/bvh_import_test.cc io/bvh_up_axis_test.cc
          cli/import_bvh_cli_test.cc cli/cli_runner.cc io/glb_edit.cc
  LIBS untangle_io untangle_solver nlohmann_json::nlohmann_json)
target_compile_definitions(bvh_tests PRIVATE
  UNTANGLE_CLI="$<TARGET_FILE:untangle-cli>"
  NODE_PROGRAM="${NODE_PROGRAM}"
  UNTANGLE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tests/tools")
target_include_directories(bvh_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(bvh_tests untangle-cli)

# --- the load-path fuzz harness: its regression corpus replayed in every build (tests/fuzz) ---
add_subdirectory(fuzz)

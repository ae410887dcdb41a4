# The peer planner (OMPL's RRT-Connect) in one library, where rrt_peer.cc is the one translation
# unit that compiles OMPL and its Boost headers; only the benchmarks and their test link it.
find_package(ompl REQUIRED)
# libompl itself only: OMPL_LIBRARIES also names Boost's development links (libboost_serialization.so,
# ...), which Debian's libompl-dev does not install. libompl.so pulls in its Boost and ODE at load time.
find_library(UNTANGLE_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH REQUIRED)
add_library(untangle_rrt_peer STATIC rrt_peer.cc rrt_problem.cc)
target_include_directories(untangle_rrt_peer SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(untangle_rrt_peer PUBLIC untangle_solver untangle_io PRIVATE ${UNTANGLE_OMPL_LIBRARY})
target_compile_options(untangle_rrt_peer PRIVATE ${UNTANGLE_WARNINGS})
# The peer as a command (rrt_command.cc), timed by --peers beside untangle-cli.
add_executable(untangle-bench-rrt rrt_command.cc bench_util.cc)
target_link_libraries(untangle-bench-rrt PRIVATE untangle_rrt_peer)
target_compile_options(untangle-bench-rrt PRIVATE ${UNTANGLE_WARNINGS})
set_target_properties(untangle-bench-rrt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# --peers times untangle-cli's own interpolate pipeline (cli/interpolate_run.h), in process and as
# the built executable.
add_executable(untangle-bench untangle_bench.cc bench_util.cc peers_bench.cc run_command.cc startup_figures.cc scaling_bench.cc bench_characters.cc)
target_link_libraries(untangle-bench PRIVATE untangle_io untangle_solver untangle_rrt_peer untangle_cli_commands)
target_compile_options(untangle-bench PRIVATE ${UNTANGLE_WARNINGS})
set_target_properties(untangle-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(untangle-bench untangle-bench-plain untangle-bench-plain-sized untangle-bench-rrt untangle-cli)
# The start-up figures time untangle-cli (and untangle-cli-mesh) against a plain Eigen program
# (startup_figures.h), all next to untangle-bench. The plain program comes twice, both built as a
# plain program is (the shared C++ runtime): as it is (the solver only) and with every object of
# the CLI's commands library linked in (and what they use) and never called, untangle-cli's size
# but for the runtime untangle-cli carries (src/cli/CMakeLists.txt): what start-up costs for the
# size alone (relocations, the loader's tables) without loading or running anything more.
add_executable(untangle-bench-plain plain_program.cc)
target_link_libraries(untangle-bench-plain PRIVATE untangle_solver)
add_executable(untangle-bench-plain-sized plain_program.cc)
target_link_libraries(untangle-bench-plain-sized PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,untangle_cli_commands>")
foreach(plain untangle-bench-plain untangle-bench-plain-sized)
  target_link_options(${plain} PRIVATE LINKER:--as-needed)
  target_compile_options(${plain} PRIVATE ${UNTANGLE_WARNINGS})
  set_target_properties(${plain} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()

# The editor's frame loop under load (headless); links the app, so it lives beside the solver bench.
add_executable(untangle-bench-editor editor_bench.cc)
target_link_libraries(untangle-bench-editor PRIVATE untangle_app untangle_io untangle_mesh_gen)
target_compile_options(untangle-bench-editor PRIVATE ${UNTANGLE_WARNINGS})
set_target_properties(untangle-bench-editor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

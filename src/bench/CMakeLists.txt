add_executable(untangle-bench untangle_bench.cc startup_figures.cc)
target_link_libraries(untangle-bench PRIVATE untangle_io untangle_solver)
target_compile_options(untangle-bench PRIVATE ${UNTANGLE_WARNINGS})
set_target_properties(untangle-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The start-up figures time untangle-cli (and untangle-cli-mesh) against a plain Eigen program of
# about its size (startup_figures.h), all three next to untangle-bench.
add_executable(untangle-bench-plain plain_program.cc)
target_link_libraries(untangle-bench-plain PRIVATE untangle_solver)
target_link_options(untangle-bench-plain PRIVATE LINKER:--as-needed)
target_compile_options(untangle-bench-plain PRIVATE ${UNTANGLE_WARNINGS})
set_target_properties(untangle-bench-plain PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(untangle-bench untangle-bench-plain untangle-cli)

# The editor's frame loop under load (headless); links the app, so it lives beside the solver bench.
add_executable(untangle-bench-editor editor_bench.cc)
target_link_libraries(untangle-bench-editor PRIVATE untangle_app untangle_io untangle_mesh_gen)
target_compile_options(untangle-bench-editor PRIVATE ${UNTANGLE_WARNINGS})
set_target_properties(untangle-bench-editor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

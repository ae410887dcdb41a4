add_executable(untangle-bench untangle_bench.cc scaling_bench.cc bench_characters.cc)
target_link_libraries(untangle-bench PRIVATE untangle_io untangle_solver)
target_compile_options(untangle-bench PRIVATE ${UNTANGLE_WARNINGS})
set_target_properties(untangle-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The editor's frame loop under load (headless); links the app, so it lives beside the solver bench.
add_executable(untangle-bench-editor editor_bench.cc)
target_link_libraries(untangle-bench-editor PRIVATE untangle_app untangle_io untangle_mesh_gen)
target_compile_options(untangle-bench-editor PRIVATE ${UNTANGLE_WARNINGS})
set_target_properties(untangle-bench-editor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

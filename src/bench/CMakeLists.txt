add_executable(untangle-bench untangle_bench.cc)
target_link_libraries(untangle-bench PRIVATE untangle_io untangle_solver)
target_compile_options(untangle-bench PRIVATE ${UNTANGLE_WARNINGS})
set_target_properties(untangle-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The solver thread and its channel to the UI.
find_package(Threads REQUIRED)
add_library(untangle_runtime STATIC pose_tools.cc solver_thread.cc clip_repair.cc)
target_link_libraries(untangle_runtime PUBLIC untangle_solver Threads::Threads)
target_compile_options(untangle_runtime PRIVATE ${UNTANGLE_WARNINGS})

# One target per module; dependencies only point down (see README.md, "Module map").
set(UNTANGLE_WARNINGS -Wall -Wextra -Wpedantic)

add_library(untangle_core INTERFACE)
target_include_directories(untangle_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(untangle_core INTERFACE Eigen3::Eigen)

add_library(untangle_rig STATIC
  rig/body.cc
  rig/euler.cc
  rig/forward_kinematics.cc
  rig/human_limits.cc
  rig/humanoid_names.cc
  rig/humanoid_recognise.cc
  rig/motion.cc
  rig/segment_distance.cc
  rig/skin_coverage.cc
  rig/skinning.cc
  rig/skeleton.cc
  rig/up_axis.cc)
target_link_libraries(untangle_rig PUBLIC untangle_core)
target_compile_options(untangle_rig PRIVATE ${UNTANGLE_WARNINGS})

add_subdirectory(solver)
add_subdirectory(mesh)
add_subdirectory(io)
# The fuzz build (UNTANGLE_FUZZ) stops at the load path: nothing below needs fuzzing, and VTK, GLFW
# and ImGui would only slow its build.
if(UNTANGLE_FUZZ)
  return()
endif()
add_subdirectory(runtime)
add_subdirectory(cli)
add_subdirectory(bench)
add_subdirectory(render)
add_subdirectory(ui)
add_subdirectory(app)

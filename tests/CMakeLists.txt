include(GoogleTest)

# One executable per module keeps link time low on two cores; one <name>_test.cc per source file.
function(untangle_test_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    UNTANGLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    UNTANGLE_BENCH_DIR="${PROJECT_SOURCE_DIR}/../shared/bench")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

add_library(untangle_test_support STATIC support/test_rig.cc)
target_include_directories(untangle_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(untangle_test_support PUBLIC untangle_solver)

untangle_test_module(rig_tests
  SOURCES rig/body_test.cc rig/euler_test.cc rig/forward_kinematics_test.cc rig/segment_distance_test.cc
  LIBS untangle_rig untangle_test_support)

untangle_test_module(solver_tests
  SOURCES solver/certify_test.cc solver/constraints_test.cc solver/energy_test.cc solver/interpolate_test.cc
          solver/path_metrics_test.cc solver/smooth_test.cc solver/unfold_test.cc
  LIBS untangle_solver untangle_test_support)

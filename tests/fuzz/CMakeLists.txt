# The load-path fuzz harness (README.md, "Sanitizers and fuzzing"). load_path_entry is the one entry
# that the libFuzzer target (fuzz preset) and the regression replay (every other build) both run.
add_library(untangle_fuzz_entry STATIC load_path_entry.cc)
target_include_directories(untangle_fuzz_entry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(untangle_fuzz_entry PUBLIC untangle_io untangle_solver)
target_compile_definitions(untangle_fuzz_entry PRIVATE
  UNTANGLE_DEFAULT_CHARACTER="${PROJECT_SOURCE_DIR}/assets/character.glb")
# (UNTANGLE_WARNINGS is set in src/, out of this directory's sight.)
target_compile_options(untangle_fuzz_entry PRIVATE -Wall -Wextra -Wpedantic)

if(UNTANGLE_FUZZ)
  # The preset compiles everything with -fsanitize=fuzzer-no-link; only this binary gets libFuzzer's main.
  add_executable(untangle-fuzz-load load_fuzzer.cc)
  target_link_libraries(untangle-fuzz-load PRIVATE untangle_fuzz_entry)
  target_link_options(untangle-fuzz-load PRIVATE -fsanitize=fuzzer)
else()
  # Every committed finding, replayed through the same entry without libFuzzer.
  untangle_test_module(fuzz_regression_tests
    SOURCES regression_replay_test.cc
    LIBS untangle_fuzz_entry)
  target_compile_definitions(fuzz_regression_tests PRIVATE
    UNTANGLE_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/regressions")
endif()

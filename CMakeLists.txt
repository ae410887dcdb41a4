cmake_minimum_required(VERSION 3.25)
# C is enabled because VTK's MPI probe needs it (see third_party/README.md).
project(untangle VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(UNTANGLE_SANITIZE "Build with -fsanitize=<value> (address,undefined or thread)" "")
# The fuzz preset: only the load path (core, rig, solver, mesh, io) and tests/fuzz, no VTK or editor.
option(UNTANGLE_FUZZ "Build only the load path and its libFuzzer target (clang; cmake --preset fuzz)" OFF)
if(UNTANGLE_SANITIZE)
  add_compile_options(-fsanitize=${UNTANGLE_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${UNTANGLE_SANITIZE})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMesh REQUIRED)
if(UNTANGLE_FUZZ)
  # tinygltf compiled here, instrumented (tests/fuzz/tinygltf_implementation.cc), under the name
  # the io module links; its image codecs come from Debian's libstb, as the prebuilt library's do.
  add_library(untangle_tinygltf STATIC tests/fuzz/tinygltf_implementation.cc)
  target_include_directories(untangle_tinygltf SYSTEM PUBLIC /usr/include/stb)
  target_link_libraries(untangle_tinygltf PUBLIC nlohmann_json::nlohmann_json stb)
  add_library(TinyGLTF::TinyGLTF ALIAS untangle_tinygltf)
  add_subdirectory(src)
  add_subdirectory(tests/fuzz)
  return()
endif()
# tinygltf: only its header is used; src/io compiles it (tinygltf_library.cc).
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
# Character generation (src/mesh): VTK builds surfaces, OpenMesh (found above) works on them.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel ImagingHybrid FiltersCore IOXML)

# The Khronos validator runs from node; tests that need it are skipped (not failed) without it.
find_program(NODE_PROGRAM node)

add_subdirectory(src)

enable_testing()
add_subdirectory(tests)

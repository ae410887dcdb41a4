# The desktop editor. The library holds the frame loop (shared by the window, --headless and the
# tests); the executable adds main.
find_package(glfw3 3.3 REQUIRED)
add_library(untangle_app STATIC
  editor_app.cc
  event_script.cc
  frame_loop.cc
  headless.cc
  imgui_gl_renderer.cc
  window.cc)
# No libGL/libOpenGL on the link line: GL comes through GlApi, loaded per context from GLFW
# (which dlopens libGL itself) or OSMesa (../shared/BUILD-NOTES.md).
target_link_libraries(untangle_app PUBLIC untangle_ui untangle_render glfw)
target_compile_options(untangle_app PRIVATE ${UNTANGLE_WARNINGS})

add_executable(untangle main.cc)
target_link_libraries(untangle PRIVATE untangle_app)
target_compile_options(untangle PRIVATE ${UNTANGLE_WARNINGS})
set_target_properties(untangle PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Where the default character is found when the editor is started outside the project root.
target_compile_definitions(untangle PRIVATE UNTANGLE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")

# GL 3.3 core renderer. Every GL call goes through GlApi (gl_api.h), loaded per context, so the
# library links no libGL/libOpenGL: the OSMesa and (later) GLFW contexts can share one binary
# without one of them silently serving the other's calls (../shared/BUILD-NOTES.md).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
if(NOT TARGET PkgConfig::STB)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
endif()

# Shaders live in shaders/ and are embedded at build time: capsule.vert -> kCapsuleVert in
# <build>/src/render/generated/render/shaders/capsule_vert.h.
set(UNTANGLE_SHADER_FILES capsule.vert capsule.frag floor.vert floor.frag skin.vert line.vert line.frag
    imgui.vert imgui.frag)
set(UNTANGLE_SHADER_HEADERS "")
foreach(shader ${UNTANGLE_SHADER_FILES})
  string(REPLACE "." "_" stem "${shader}")
  string(REPLACE "_" ";" parts "${stem}")
  set(constant "k")
  foreach(part ${parts})
    string(SUBSTRING "${part}" 0 1 first)
    string(SUBSTRING "${part}" 1 -1 rest)
    string(TOUPPER "${first}" first)
    string(APPEND constant "${first}${rest}")
  endforeach()
  set(input "${PROJECT_SOURCE_DIR}/shaders/${shader}")
  set(output "${CMAKE_CURRENT_BINARY_DIR}/generated/render/shaders/${stem}.h")
  add_custom_command(
    OUTPUT "${output}"
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DNAME=${constant}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_shader.cmake"
    DEPENDS "${input}" "${CMAKE_CURRENT_SOURCE_DIR}/embed_shader.cmake"
    COMMENT "Embedding shader ${shader}"
    VERBATIM)
  list(APPEND UNTANGLE_SHADER_HEADERS "${output}")
endforeach()

add_library(untangle_render STATIC
  gl_api.cc
  gl_program.cc
  offscreen_target.cc
  osmesa_context.cc
  overlay_renderer.cc
  png_read.cc
  png_write.cc
  scene_renderer.cc
  skin_renderer.cc
  ${UNTANGLE_SHADER_HEADERS})
# PUBLIC: the editor's ImGui renderer (src/app, which may see ImGui; render may not) embeds
# imgui.vert/.frag from the same generated directory.
target_include_directories(untangle_render PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(untangle_render PUBLIC untangle_rig PRIVATE PkgConfig::OSMESA PkgConfig::STB)
target_compile_options(untangle_render PRIVATE ${UNTANGLE_WARNINGS})

# The seed of `untangle --headless --screenshot`.
add_executable(untangle-render-shot tools/render_shot.cc)
target_link_libraries(untangle-render-shot PRIVATE untangle_render untangle_io)
target_compile_options(untangle-render-shot PRIVATE ${UNTANGLE_WARNINGS})
set_target_properties(untangle-render-shot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

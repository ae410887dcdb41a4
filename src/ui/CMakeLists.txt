# The editor's logic (no window, no GL calls) and its ImGui panels. Tests drive it headless.
if(NOT TARGET PkgConfig::IMGUI)
  # GLOBAL: src/app and the tests use the same imported target.
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui)
endif()
add_library(untangle_ui STATIC
  editor.cc
  editor_files.cc
  editor_solve.cc
  editor_checks.cc
  panels.cc
  panels_dialogs.cc
  picking.cc
  timeline.cc
  undo_stack.cc
  viewport.cc
  modal_transform.cc
  rotate_gizmo.cc
  file_browser.cc
  pose_library.cc
  plot_axes.cc
  panels_solve.cc
  panels_timeline.cc
  editor_repair.cc
  panels_repair.cc)
# render for the camera type (OrbitCamera, framing) only: ui makes no GL calls.
target_link_libraries(untangle_ui PUBLIC untangle_runtime untangle_io untangle_render PkgConfig::IMGUI)
target_compile_options(untangle_ui PRIVATE ${UNTANGLE_WARNINGS})

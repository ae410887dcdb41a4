// The frame loop on an OSMesa context: no display needed. Input is whatever the caller put into
// ImGui's IO (nothing, for --headless); display size and delta time are fed here.
#include <chrono>
#include <cstdio>

#include "app/editor_app.h"
#include "app/run.h"
#include "render/osmesa_context.h"
#include "render/png_write.h"
#include "ui/keys.h"

namespace untangle::app {

void map_keys_like_glfw() {
  ImGuiIO& io = ImGui::GetIO();
  io.KeyMap[ImGuiKey_Tab] = ui::keys::kTab;
  io.KeyMap[ImGuiKey_LeftArrow] = ui::keys::kLeft;
  io.KeyMap[ImGuiKey_RightArrow] = ui::keys::kRight;
  io.KeyMap[ImGuiKey_UpArrow] = ui::keys::kUp;
  io.KeyMap[ImGuiKey_DownArrow] = ui::keys::kDown;
  io.KeyMap[ImGuiKey_PageUp] = ui::keys::kPageUp;
  io.KeyMap[ImGuiKey_PageDown] = ui::keys::kPageDown;
  io.KeyMap[ImGuiKey_Home] = ui::keys::kHome;
  io.KeyMap[ImGuiKey_End] = ui::keys::kEnd;
  io.KeyMap[ImGuiKey_Insert] = ui::keys::kInsert;
  io.KeyMap[ImGuiKey_Delete] = ui::keys::kDelete;
  io.KeyMap[ImGuiKey_Backspace] = ui::keys::kBackspace;
  io.KeyMap[ImGuiKey_Space] = ui::keys::kSpace;
  io.KeyMap[ImGuiKey_Enter] = ui::keys::kEnter;
  io.KeyMap[ImGuiKey_Escape] = ui::keys::kEscape;
  io.KeyMap[ImGuiKey_KeyPadEnter] = ui::keys::kKpEnter;
  io.KeyMap[ImGuiKey_A] = ui::keys::kA;
  io.KeyMap[ImGuiKey_C] = ui::keys::kC;
  io.KeyMap[ImGuiKey_V] = ui::keys::kV;
  io.KeyMap[ImGuiKey_X] = ui::keys::kX;
  io.KeyMap[ImGuiKey_Y] = ui::keys::kY;
  io.KeyMap[ImGuiKey_Z] = ui::keys::kZ;
}

int run_headless(const RunOptions& options) {
  auto context = render::OsmesaContext::create(options.width, options.height);
  if (!context.is_ok()) {
    std::fprintf(stderr, "untangle: %s\n", context.status().message().c_str());
    return 3;
  }
  render::GlApi gl;
  Status loaded = render::load_gl_api(&render::OsmesaContext::get_proc, gl);
  if (!loaded.is_ok()) {
    std::fprintf(stderr, "untangle: %s\n", loaded.message().c_str());
    return 3;
  }
  auto app = EditorApp::create(gl, options.state_dir);
  if (!app.is_ok()) {
    std::fprintf(stderr, "untangle: %s\n", app.status().message().c_str());
    return 3;
  }
  map_keys_like_glfw();
  (*app)->panels().asset_dirs = {"assets", options.asset_dir};
  int code = 0;
  if (!options.file.empty()) {
    Status s = (*app)->open(options.file);
    if (!s.is_ok()) {
      // The UI shows it too (it stays running with nothing open); the exit code tells scripts.
      std::fprintf(stderr, "untangle: %s\n", s.message().c_str());
      code = 2;
    }
  }
  ui::Editor& editor = (*app)->editor();
  if (options.steps_per_frame > 0) editor.set_steps_per_frame(options.steps_per_frame);
  for (const std::string& name : options.pins) {
    const int j = editor.has_character() ? editor.character().skeleton.find(name) : -1;
    if (j < 0) std::fprintf(stderr, "untangle: no joint '%s' to pin.\n", name.c_str());
    else editor.toggle_pin(j);
  }
  if (!options.select.empty() && editor.has_character()) editor.select(editor.character().skeleton.find(options.select));
  if (!options.interpolate_to.empty()) {
    editor.set_mode(ui::SolveMode::kInterpolate);
    editor.set_slot(0);
    Status s = editor.set_slot_from_file(1, options.interpolate_to);
    if (!s.is_ok()) {
      std::fprintf(stderr, "untangle: %s\n", s.message().c_str());
      code = 2;
    }
  }
  if (options.play) editor.play();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(options.width), float(options.height));
  auto last = std::chrono::steady_clock::now();
  const int frames = options.frames > 0 ? options.frames : 1;
  for (int f = 0; f < frames; ++f) {
    const auto now = std::chrono::steady_clock::now();
    double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    if (f == 0 || dt <= 0.0) dt = 1.0 / 60.0;
    io.DeltaTime = float(dt);
    if (options.mouse_x >= 0.0 && options.mouse_y >= 0.0) {
      io.MousePos = ImVec2(float(options.mouse_x), float(options.mouse_y));
    }
    (*app)->frame(options.width, options.height, dt);
  }
  if (!options.screenshot.empty()) {
    Status s = render::png_write(options.screenshot, options.width, options.height, (*context)->read_rgba());
    if (!s.is_ok()) {
      std::fprintf(stderr, "untangle: %s\n", s.message().c_str());
      return 2;
    }
  }
  app->reset();  // GL objects go while the context is current
  return code;
}

}  // namespace untangle::app

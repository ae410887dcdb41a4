// The headless platform: an OSMesa context, no display, no real input (scripted input and the
// start-up flags are all there is). The frame loop is frame_loop.cc's, as in the window.
#include <cstdio>

#include "app/editor_app.h"
#include "app/frame_loop.h"
#include "app/run.h"
#include "render/osmesa_context.h"
#include "ui/keys.h"

namespace untangle::app {
namespace {

class HeadlessPlatform : public Platform {
 public:
  HeadlessPlatform(std::unique_ptr<render::OsmesaContext> context, const render::GlApi& gl, int width, int height)
      : context_(std::move(context)), gl_(gl), width_(width), height_(height) {}
  const render::GlApi& gl() const override { return gl_; }
  bool interactive() const override { return false; }
  void attach(EditorApp&) override { map_keys_like_glfw(); }
  bool poll(std::vector<std::string>*) override {
    ImGui::GetIO().DisplaySize = ImVec2(float(width_), float(height_));
    return false;
  }
  void framebuffer_size(int* width, int* height) const override {
    *width = width_;
    *height = height_;
  }
  std::vector<std::uint8_t> read_rgba(int, int) const override { return context_->read_rgba(); }

 private:
  std::unique_ptr<render::OsmesaContext> context_;
  render::GlApi gl_;
  int width_, height_;
};

}  // namespace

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
  HeadlessPlatform platform(std::move(*context), gl, options.width, options.height);
  return run_frame_loop(platform, options);
}

}  // namespace untangle::app

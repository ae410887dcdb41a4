// The window platform: GLFW (GL 3.3 core) gives the surface and the real events, which Debian's
// GLFW backend for ImGui (it needs no GL) feeds into ImGui's IO. The frame loop is frame_loop.cc's,
// as headless; drawing goes through our GlApi.
// glcorearb.h (through gl_api.h) declares GL; GLFW must not pull in GL/gl.h as well.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/editor_app.h"
#include "app/frame_loop.h"
#include "app/run.h"

namespace untangle::app {
namespace {

void* glfw_get_proc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

std::vector<std::string> g_dropped;  // filled by the drop callback during glfwPollEvents

void on_drop(GLFWwindow*, int count, const char** paths) {
  for (int i = 0; i < count; ++i) g_dropped.emplace_back(paths[i]);
}

void on_error(int, const char* description) { std::fprintf(stderr, "untangle: GLFW: %s\n", description); }

// ImGui 1.86 reads keys as held or not once a frame, so a tap pressed and released between two
// frames (a quick typist, xdotool) would never be seen. Taps seen by this callback (which the
// backend chains to) are held down for one frame.
std::vector<int> g_pressed;       // keys pressed during this glfwPollEvents
std::vector<int> g_release_next;  // taps held down for the frame just drawn

void on_key(GLFWwindow*, int key, int, int action, int) {
  if (action == GLFW_PRESS && key >= 0) g_pressed.push_back(key);
}

void hold_taps_for_a_frame() {
  ImGuiIO& io = ImGui::GetIO();
  for (const int key : g_pressed) {
    if (key < IM_ARRAYSIZE(io.KeysDown) && !io.KeysDown[key]) {
      io.KeysDown[key] = true;
      g_release_next.push_back(key);
    }
  }
  g_pressed.clear();
}

void release_held_taps() {
  ImGuiIO& io = ImGui::GetIO();
  for (const int key : g_release_next) io.KeysDown[key] = false;
  g_release_next.clear();
}

class WindowPlatform : public Platform {
 public:
  WindowPlatform(GLFWwindow* window, const render::GlApi& gl) : window_(window), gl_(gl) {}
  const render::GlApi& gl() const override { return gl_; }
  bool interactive() const override { return true; }
  void attach(EditorApp&) override {
    glfwSetKeyCallback(window_, on_key);  // first, so that the backend's own callback chains to it
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    glfwSetDropCallback(window_, on_drop);
  }
  void detach() override { ImGui_ImplGlfw_Shutdown(); }
  bool poll(std::vector<std::string>* dropped) override {
    release_held_taps();
    glfwPollEvents();
    hold_taps_for_a_frame();
    dropped->insert(dropped->end(), g_dropped.begin(), g_dropped.end());
    g_dropped.clear();
    ImGui_ImplGlfw_NewFrame();
    if (!glfwWindowShouldClose(window_)) return false;
    glfwSetWindowShouldClose(window_, GLFW_FALSE);  // the editor decides (it may ask first)
    return true;
  }
  void framebuffer_size(int* width, int* height) const override { glfwGetFramebufferSize(window_, width, height); }
  void set_title(const std::string& title) override { glfwSetWindowTitle(window_, title.c_str()); }
  std::vector<std::uint8_t> read_rgba(int width, int height) const override {
    std::vector<std::uint8_t> rgba(std::size_t(width) * height * 4);
    gl_.read_pixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    // GL reads bottom-up; callers want the top row first.
    std::vector<std::uint8_t> flipped(rgba.size());
    const std::size_t row = std::size_t(width) * 4;
    for (int y = 0; y < height; ++y) std::copy_n(&rgba[(height - 1 - y) * row], row, &flipped[y * row]);
    return flipped;
  }
  void present() override { glfwSwapBuffers(window_); }

 private:
  GLFWwindow* window_;
  render::GlApi gl_;
};

}  // namespace

int run_window(const RunOptions& options) {
  glfwSetErrorCallback(on_error);
  if (!glfwInit()) {
    const char* display = std::getenv("DISPLAY");
    if (display == nullptr || *display == '\0') {
      std::fprintf(stderr,
                   "untangle: there is no display (DISPLAY is not set). Run it on a desktop, under "
                   "xvfb-run, or with --headless --frames N --screenshot out.png.\n");
    } else {
      std::fprintf(stderr, "untangle: GLFW could not start on display %s.\n", display);
    }
    return 3;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(options.width, options.height, "Untangle", nullptr, nullptr);
  if (window == nullptr) {
    std::fprintf(stderr, "untangle: could not open an OpenGL 3.3 core window.\n");
    glfwTerminate();
    return 3;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  render::GlApi gl;
  Status loaded = render::load_gl_api(&glfw_get_proc, gl);
  int code = 3;
  if (loaded.is_ok()) {
    WindowPlatform platform(window, gl);
    code = run_frame_loop(platform, options);
  } else {
    std::fprintf(stderr, "untangle: %s\n", loaded.message().c_str());
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

}  // namespace untangle::app

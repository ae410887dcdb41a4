// The frame loop in a GLFW window (GL 3.3 core). ImGui gets its input from Debian's GLFW backend
// (which needs no GL); drawing goes through our GlApi like headless.
// glcorearb.h (through gl_api.h) declares GL; GLFW must not pull in GL/gl.h as well.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/editor_app.h"
#include "app/run.h"
#include "render/png_write.h"

namespace untangle::app {
namespace {

void* glfw_get_proc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

std::vector<std::string> g_dropped;  // filled by the drop callback during glfwPollEvents

void on_drop(GLFWwindow*, int count, const char** paths) {
  for (int i = 0; i < count; ++i) g_dropped.emplace_back(paths[i]);
}

void on_error(int, const char* description) { std::fprintf(stderr, "untangle: GLFW: %s\n", description); }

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
  auto app = loaded.is_ok() ? EditorApp::create(gl, options.state_dir) : StatusOr<std::unique_ptr<EditorApp>>(loaded);
  if (!app.is_ok()) {
    std::fprintf(stderr, "untangle: %s\n", app.status().message().c_str());
    glfwDestroyWindow(window);
    glfwTerminate();
    return 3;
  }
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  glfwSetDropCallback(window, on_drop);
  EditorApp& editor_app = **app;
  editor_app.panels().asset_dirs = {"assets", options.asset_dir};
  if (!options.file.empty()) editor_app.open(options.file);
  if (editor_app.editor().autosave_available()) editor_app.panels().offer_autosave();
  if (options.play) editor_app.editor().play();

  std::string title;
  double last = glfwGetTime();
  for (int frame = 0; options.frames <= 0 || frame < options.frames; ++frame) {
    glfwPollEvents();
    // A drop asks first when it would replace unsaved work (the panels' question).
    for (const std::string& path : g_dropped)
      editor_app.panels().request_open(editor_app.editor(), editor_app.viewport(), path);
    g_dropped.clear();
    if (glfwWindowShouldClose(window)) {
      glfwSetWindowShouldClose(window, GLFW_FALSE);
      editor_app.panels().request_close(editor_app.editor());
    }
    if (editor_app.panels().quit()) break;
    if (const std::string now_title = editor_app.editor().window_title(); now_title != title) {
      title = now_title;
      glfwSetWindowTitle(window, title.c_str());
    }
    const double now = glfwGetTime();
    const double dt = now > last ? now - last : 1.0 / 60.0;
    last = now;
    int fb_width = 0, fb_height = 0;
    glfwGetFramebufferSize(window, &fb_width, &fb_height);
    ImGui_ImplGlfw_NewFrame();
    editor_app.frame(fb_width, fb_height, dt);
    const bool last_frame = options.frames > 0 && frame + 1 == options.frames;
    if (last_frame && !options.screenshot.empty()) {
      std::vector<std::uint8_t> rgba(std::size_t(fb_width) * fb_height * 4);
      gl.read_pixels(0, 0, fb_width, fb_height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
      // GL reads bottom-up; PNG wants the top row first.
      std::vector<std::uint8_t> flipped(rgba.size());
      const std::size_t row = std::size_t(fb_width) * 4;
      for (int y = 0; y < fb_height; ++y) std::copy_n(&rgba[(fb_height - 1 - y) * row], row, &flipped[y * row]);
      Status s = render::png_write(options.screenshot, fb_width, fb_height, flipped);
      if (!s.is_ok()) std::fprintf(stderr, "untangle: %s\n", s.message().c_str());
    }
    glfwSwapBuffers(window);
  }
  // A clean exit (nothing unsaved, or the user discarded it) needs no autosave next time; an
  // exit with unsaved work (--frames ran out) keeps it for the next start to offer.
  if (editor_app.panels().autosave_unanswered()) {
    // Keep the earlier session's autosave: the user has not said what to do with it.
  } else if (!editor_app.editor().dirty() || editor_app.panels().discarded()) {
    editor_app.editor().discard_autosave();
  } else {
    editor_app.editor().autosave_now();
  }
  ImGui_ImplGlfw_Shutdown();
  app->reset();
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}

}  // namespace untangle::app

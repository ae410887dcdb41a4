#pragma once
// Draws Dear ImGui's draw lists on our own GlApi (shaders/imgui.*), because Debian's prebuilt
// OpenGL3 backend loads libGL itself and fails under OSMesa: this way the same UI renders in the
// GLFW window and headless.
#include <imgui.h>

#include <memory>

#include "core/status.h"
#include "render/gl_api.h"

namespace untangle::app {

class ImguiGlRenderer {
 public:
  // Builds the font atlas texture of the current ImGui context; the GL context must be current.
  static StatusOr<std::unique_ptr<ImguiGlRenderer>> create(const render::GlApi& gl);
  ~ImguiGlRenderer();
  ImguiGlRenderer(const ImguiGlRenderer&) = delete;
  ImguiGlRenderer& operator=(const ImguiGlRenderer&) = delete;

  // fb_width x fb_height: the framebuffer in pixels (DisplaySize * DisplayFramebufferScale).
  void draw(const ImDrawData* data, int fb_width, int fb_height);

 private:
  explicit ImguiGlRenderer(const render::GlApi& gl) : gl_(gl) {}
  render::GlApi gl_;
  GLuint program_ = 0, vao_ = 0, vbo_ = 0, ibo_ = 0, font_texture_ = 0;
  GLint projection_location_ = -1, texture_location_ = -1;
};

}  // namespace untangle::app

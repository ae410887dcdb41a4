#pragma once
// A small colour texture + depth buffer to render into (the A/B slot previews), then show as an
// ImGui image. The texture's rows run bottom-up, as GL renders them.
#include <memory>

#include "core/status.h"
#include "render/gl_api.h"

namespace untangle::render {

class OffscreenTarget {
 public:
  static StatusOr<std::unique_ptr<OffscreenTarget>> create(const GlApi& gl, int width, int height);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  void bind();    // later draws go into the texture
  void unbind();  // back to the default framebuffer (window or OSMesa buffer)
  GLuint texture() const { return texture_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  explicit OffscreenTarget(const GlApi& gl) : gl_(gl) {}
  GlApi gl_;
  GLuint framebuffer_ = 0, texture_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace untangle::render

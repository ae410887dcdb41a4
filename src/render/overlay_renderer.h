#pragma once
// Viewport overlays: coloured lines (bones, closest pairs, pin anchors) and round points (joints,
// pins), drawn on top of the scene so a joint inside the mesh can still be seen and clicked.
#include <memory>
#include <vector>

#include "core/status.h"
#include "core/types.h"
#include "render/gl_api.h"
#include "render/scene_renderer.h"

namespace untangle::render {

struct OverlayVertex {
  float position[3];
  float color[4];
};

struct Overlay {
  std::vector<OverlayVertex> lines;   // pairs of vertices
  std::vector<OverlayVertex> points;
  float point_size = 9.0f;            // pixels
  void line(const Vec3& a, const Vec3& b, const Vec4& color_a, const Vec4& color_b);
  void point(const Vec3& p, const Vec4& color);
  void clear() { lines.clear(); points.clear(); }
};

class OverlayRenderer {
 public:
  static StatusOr<std::unique_ptr<OverlayRenderer>> create(const GlApi& gl);
  ~OverlayRenderer();
  OverlayRenderer(const OverlayRenderer&) = delete;
  OverlayRenderer& operator=(const OverlayRenderer&) = delete;

  // Draws without depth test, blended, into the current frame.
  void draw(const Overlay& overlay, const OrbitCamera& camera, int width, int height);

 private:
  explicit OverlayRenderer(const GlApi& gl) : gl_(gl) {}
  void draw_batch(const std::vector<OverlayVertex>& vertices, GLenum mode);
  GlApi gl_;
  GLuint program_ = 0, vao_ = 0, vbo_ = 0;
};

}  // namespace untangle::render

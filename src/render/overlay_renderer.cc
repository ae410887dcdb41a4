#include "render/overlay_renderer.h"

#include "render/gl_program.h"
#include "render/shaders/line_frag.h"
#include "render/shaders/line_vert.h"

namespace untangle::render {
namespace {

OverlayVertex vertex(const Vec3& p, const Vec4& c) {
  return {{float(p.x()), float(p.y()), float(p.z())}, {float(c[0]), float(c[1]), float(c[2]), float(c[3])}};
}

}  // namespace

void Overlay::line(const Vec3& a, const Vec3& b, const Vec4& color_a, const Vec4& color_b) {
  lines.push_back(vertex(a, color_a));
  lines.push_back(vertex(b, color_b));
}

void Overlay::point(const Vec3& p, const Vec4& color) { points.push_back(vertex(p, color)); }

StatusOr<std::unique_ptr<OverlayRenderer>> OverlayRenderer::create(const GlApi& gl) {
  std::unique_ptr<OverlayRenderer> self(new OverlayRenderer(gl));
  StatusOr<GLuint> program = link_program(gl, shaders::kLineVert, shaders::kLineFrag, "overlay");
  if (!program.is_ok()) return program.status();
  self->program_ = *program;
  gl.gen_vertex_arrays(1, &self->vao_);
  gl.bind_vertex_array(self->vao_);
  gl.gen_buffers(1, &self->vbo_);
  gl.bind_buffer(GL_ARRAY_BUFFER, self->vbo_);
  gl.vertex_attrib_pointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex), nullptr);
  gl.enable_vertex_attrib_array(0);
  gl.vertex_attrib_pointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                           reinterpret_cast<const void*>(3 * sizeof(float)));
  gl.enable_vertex_attrib_array(1);
  gl.bind_vertex_array(0);
  Status ok = check_gl(gl, "OverlayRenderer setup");
  if (!ok.is_ok()) return ok;
  return self;
}

OverlayRenderer::~OverlayRenderer() {
  gl_.delete_buffers(1, &vbo_);
  gl_.delete_vertex_arrays(1, &vao_);
  if (program_ != 0) gl_.delete_program(program_);
}

void OverlayRenderer::draw_batch(const std::vector<OverlayVertex>& vertices, GLenum mode) {
  if (vertices.empty()) return;
  gl_.bind_buffer(GL_ARRAY_BUFFER, vbo_);
  gl_.buffer_data(GL_ARRAY_BUFFER, vertices.size() * sizeof(OverlayVertex), vertices.data(), GL_STREAM_DRAW);
  gl_.draw_arrays(mode, 0, GLsizei(vertices.size()));
}

void OverlayRenderer::draw(const Overlay& overlay, const OrbitCamera& camera, int width, int height) {
  const Eigen::Matrix4f view_projection = (camera.projection(double(width) / height) * camera.view()).cast<float>();
  gl_.disable(GL_DEPTH_TEST);
  gl_.enable(GL_BLEND);
  gl_.blend_func(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl_.enable(GL_PROGRAM_POINT_SIZE);
  gl_.use_program(program_);
  gl_.uniform_matrix4fv(gl_.get_uniform_location(program_, "u_view_projection"), 1, GL_FALSE, view_projection.data());
  gl_.uniform1f(gl_.get_uniform_location(program_, "u_point_size"), overlay.point_size);
  const GLint round = gl_.get_uniform_location(program_, "u_round_points");
  gl_.bind_vertex_array(vao_);
  gl_.uniform1i(round, 0);
  draw_batch(overlay.lines, GL_LINES);
  gl_.uniform1i(round, 1);
  draw_batch(overlay.points, GL_POINTS);
  gl_.bind_vertex_array(0);
  gl_.use_program(0);
  gl_.disable(GL_BLEND);
  gl_.enable(GL_DEPTH_TEST);
}

}  // namespace untangle::render

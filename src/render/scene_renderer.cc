#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "render/gl_program.h"
#include "render/shaders/capsule_frag.h"
#include "render/shaders/capsule_vert.h"
#include "render/shaders/floor_frag.h"
#include "render/shaders/floor_vert.h"

namespace untangle::render {
namespace {

constexpr double kMaxPitch = 89.0 * kDegToRad;
// Capsule tessellation: slices around the axis, rings per hemisphere (pole to equator).
constexpr int kSlices = 32;
constexpr int kHemisphereRings = 8;

Eigen::Matrix4f to_float(const Mat4& m) { return m.cast<float>(); }

void set_vec3(const GlApi& gl, GLint location, const Vec3& v) {
  const Eigen::Vector3f f = v.cast<float>();
  gl.uniform3fv(location, 1, f.data());
}

Vec3 color_of(const std::array<std::uint8_t, 3>& c) { return Vec3(c[0], c[1], c[2]) / 255.0; }

}  // namespace

Vec3 OrbitCamera::eye() const {
  const double p = std::clamp(pitch, -kMaxPitch, kMaxPitch);
  return target + distance * Vec3(std::cos(p) * std::sin(yaw), std::sin(p), std::cos(p) * std::cos(yaw));
}

Mat4 OrbitCamera::view() const {
  const Vec3 e = eye();
  const Vec3 f = (target - e).normalized();
  const Vec3 s = f.cross(Vec3::UnitY()).normalized();
  const Vec3 u = s.cross(f);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Mat4 OrbitCamera::projection(double aspect) const {
  const double f = 1.0 / std::tan(0.5 * fov_y);
  Mat4 m = Mat4::Zero();
  if (orthographic) {
    const double half_height = distance / f;
    m(0, 0) = 1.0 / (half_height * aspect);
    m(1, 1) = 1.0 / half_height;
    m(2, 2) = -2.0 / (far_plane - near_plane);
    m(2, 3) = -(far_plane + near_plane) / (far_plane - near_plane);
    m(3, 3) = 1.0;
    return m;
  }
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  m(2, 3) = 2.0 * far_plane * near_plane / (near_plane - far_plane);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Vector2d project_to_pixel(const OrbitCamera& camera, int width, int height, const Vec3& world) {
  const Vec4 clip = camera.projection(double(width) / height) * camera.view() * world.homogeneous();
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return {(0.5 * x + 0.5) * width, (0.5 - 0.5 * y) * height};
}

OrbitCamera frame_body(const rig::Body& body, const rig::JointFrames& frames, double yaw, double pitch) {
  OrbitCamera camera;
  camera.yaw = yaw;
  camera.pitch = pitch;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const rig::Segment& s : body.segments) {
    for (const Vec3& p : {rig::segment_start(frames, s), rig::segment_end(frames, s)}) {
      lo = lo.cwiseMin(p - Vec3::Constant(s.radius));
      hi = hi.cwiseMax(p + Vec3::Constant(s.radius));
    }
  }
  if (body.segments.empty()) return camera;
  camera.target = 0.5 * (lo + hi);
  // The bounding sphere fits the view's narrow (vertical) angle whatever the yaw and pitch.
  const double radius = std::max(0.5 * (hi - lo).norm(), 1e-3);
  camera.distance = 1.05 * radius / std::sin(0.5 * camera.fov_y);
  camera.near_plane = std::max(1e-3, 0.02 * camera.distance);
  camera.far_plane = 50.0 * camera.distance;
  return camera;
}

double lowest_point(const rig::Body& body, const rig::JointFrames& frames) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const rig::Segment& s : body.segments) {
    lowest = std::min({lowest, rig::segment_start(frames, s).y() - s.radius, rig::segment_end(frames, s).y() - s.radius});
  }
  return std::isfinite(lowest) ? lowest : 0.0;
}

StatusOr<std::unique_ptr<SceneRenderer>> SceneRenderer::create(const GlApi& gl) {
  std::unique_ptr<SceneRenderer> renderer(new SceneRenderer(gl));
  Status status = renderer->init();
  if (!status.is_ok()) return status;
  return renderer;
}

Status SceneRenderer::init() {
  StatusOr<GLuint> capsule = link_program(gl_, shaders::kCapsuleVert, shaders::kCapsuleFrag, "capsule");
  if (!capsule.is_ok()) return capsule.status();
  capsule_program_ = *capsule;
  StatusOr<GLuint> floor = link_program(gl_, shaders::kFloorVert, shaders::kFloorFrag, "floor");
  if (!floor.is_ok()) return floor.status();
  floor_program_ = *floor;

  // Unit capsule: rings from the p0 pole up to the equator (end 0), then the same equator again
  // up to the p1 pole (end 1). The two equator copies are where the vertex shader stretches the
  // cylinder, so the band between them is the capsule's straight part.
  std::vector<float> vertices;  // (direction xyz, end) per vertex
  const int rings = 2 * (kHemisphereRings + 1);
  for (int r = 0; r < rings; ++r) {
    const bool top = r > kHemisphereRings;
    const int k = top ? r - 1 : r;  // 0..2*kHemisphereRings, the equator twice
    const double latitude = -0.5 * kPi + kPi * k / (2.0 * kHemisphereRings);
    for (int s = 0; s <= kSlices; ++s) {
      const double longitude = 2.0 * kPi * s / kSlices;
      vertices.push_back(float(std::cos(latitude) * std::cos(longitude)));
      vertices.push_back(float(std::cos(latitude) * std::sin(longitude)));
      vertices.push_back(float(std::sin(latitude)));
      vertices.push_back(top ? 1.0f : 0.0f);
    }
  }
  std::vector<GLuint> indices;
  for (int r = 0; r + 1 < rings; ++r) {
    for (int s = 0; s < kSlices; ++s) {
      const GLuint a = r * (kSlices + 1) + s, b = a + 1, c = a + (kSlices + 1), d = c + 1;
      indices.insert(indices.end(), {a, b, d, a, d, c});
    }
  }
  capsule_index_count_ = static_cast<GLsizei>(indices.size());
  gl_.gen_vertex_arrays(1, &capsule_vao_);
  gl_.bind_vertex_array(capsule_vao_);
  gl_.gen_buffers(1, &capsule_vbo_);
  gl_.bind_buffer(GL_ARRAY_BUFFER, capsule_vbo_);
  gl_.buffer_data(GL_ARRAY_BUFFER, vertices.size() * sizeof(float), vertices.data(), GL_STATIC_DRAW);
  gl_.gen_buffers(1, &capsule_ibo_);
  gl_.bind_buffer(GL_ELEMENT_ARRAY_BUFFER, capsule_ibo_);
  gl_.buffer_data(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(GLuint), indices.data(), GL_STATIC_DRAW);
  gl_.vertex_attrib_pointer(0, 3, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
  gl_.enable_vertex_attrib_array(0);
  gl_.vertex_attrib_pointer(1, 1, GL_FLOAT, GL_FALSE, 4 * sizeof(float),
                            reinterpret_cast<const void*>(3 * sizeof(float)));
  gl_.enable_vertex_attrib_array(1);

  const float corners[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  gl_.gen_vertex_arrays(1, &floor_vao_);
  gl_.bind_vertex_array(floor_vao_);
  gl_.gen_buffers(1, &floor_vbo_);
  gl_.bind_buffer(GL_ARRAY_BUFFER, floor_vbo_);
  gl_.buffer_data(GL_ARRAY_BUFFER, sizeof(corners), corners, GL_STATIC_DRAW);
  gl_.vertex_attrib_pointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  gl_.enable_vertex_attrib_array(0);
  gl_.bind_vertex_array(0);
  return check_gl(gl_, "SceneRenderer setup");
}

SceneRenderer::~SceneRenderer() {
  if (gl_.delete_buffers == nullptr) return;
  const GLuint buffers[] = {capsule_vbo_, capsule_ibo_, floor_vbo_};
  gl_.delete_buffers(3, buffers);
  const GLuint arrays[] = {capsule_vao_, floor_vao_};
  gl_.delete_vertex_arrays(2, arrays);
  if (capsule_program_ != 0) gl_.delete_program(capsule_program_);
  if (floor_program_ != 0) gl_.delete_program(floor_program_);
}

Status SceneRenderer::draw(const rig::Body& body, const rig::JointFrames& frames, const OrbitCamera& camera,
                           const SceneStyle& style, int width, int height) {
  begin_frame(camera, style, width, height);
  draw_capsules(body, frames, camera, style, width, height, style.capsule_color, 1.0);
  return check_gl(gl_, "SceneRenderer::draw");
}

void SceneRenderer::begin_frame(const OrbitCamera& camera, const SceneStyle& style, int width, int height) {
  const Vec3 background = color_of(style.background);
  gl_.viewport(0, 0, width, height);
  gl_.disable(GL_SCISSOR_TEST);
  gl_.clear_color(float(background.x()), float(background.y()), float(background.z()), 1.0f);
  gl_.enable(GL_DEPTH_TEST);
  gl_.depth_func(GL_LESS);
  gl_.depth_mask(GL_TRUE);
  gl_.disable(GL_BLEND);
  gl_.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!style.draw_floor) return;

  const Eigen::Matrix4f view_projection = to_float(camera.projection(double(width) / height) * camera.view());
  // Centred under the camera's target so the faded edge never comes into a framed view.
  const Vec3 center(camera.target.x(), style.floor_height, camera.target.z());
  gl_.use_program(floor_program_);
  auto at = [&](const char* name) { return gl_.get_uniform_location(floor_program_, name); };
  gl_.uniform_matrix4fv(at("u_view_projection"), 1, GL_FALSE, view_projection.data());
  set_vec3(gl_, at("u_center"), center);
  gl_.uniform1f(at("u_extent"), float(style.floor_extent));
  gl_.uniform1f(at("u_spacing"), float(style.grid_spacing));
  set_vec3(gl_, at("u_floor_color"), style.floor_color);
  set_vec3(gl_, at("u_line_color"), style.grid_color);
  set_vec3(gl_, at("u_background"), background);
  // Seen from below, the floor is only a reference: it writes no depth, so the body drawn after it
  // shows through instead of being hidden by the grid.
  const bool from_below = camera.eye().y() < style.floor_height;
  if (from_below) gl_.depth_mask(GL_FALSE);
  gl_.bind_vertex_array(floor_vao_);
  gl_.draw_arrays(GL_TRIANGLES, 0, 6);
  gl_.bind_vertex_array(0);
  gl_.use_program(0);
  if (from_below) gl_.depth_mask(GL_TRUE);
}

void SceneRenderer::draw_capsules(const rig::Body& body, const rig::JointFrames& frames, const OrbitCamera& camera,
                                  const SceneStyle& style, int width, int height, const Vec3& color,
                                  double alpha) {
  const Eigen::Matrix4f view_projection = to_float(camera.projection(double(width) / height) * camera.view());
  begin_translucent(gl_, alpha);
  gl_.use_program(capsule_program_);
  auto at = [&](const char* name) { return gl_.get_uniform_location(capsule_program_, name); };
  gl_.uniform_matrix4fv(at("u_view_projection"), 1, GL_FALSE, view_projection.data());
  set_vec3(gl_, at("u_eye"), camera.eye());
  set_vec3(gl_, at("u_light_direction"), style.light_direction.normalized());
  set_vec3(gl_, at("u_color"), color);
  gl_.uniform1f(at("u_alpha"), float(alpha));
  const GLint p0 = at("u_p0"), p1 = at("u_p1"), radius = at("u_radius");
  gl_.bind_vertex_array(capsule_vao_);
  for (const rig::Segment& s : body.segments) {
    set_vec3(gl_, p0, rig::segment_start(frames, s));
    set_vec3(gl_, p1, rig::segment_end(frames, s));
    gl_.uniform1f(radius, float(s.radius));
    gl_.draw_elements(GL_TRIANGLES, capsule_index_count_, GL_UNSIGNED_INT, nullptr);
  }
  gl_.bind_vertex_array(0);
  gl_.use_program(0);
  end_translucent(gl_);
}

}  // namespace untangle::render

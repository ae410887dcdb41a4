#pragma once
// The scene renderer: the capsules of a rig::Body at a pose over a floor grid, lit, from an orbit
// camera. GL 3.3 core through GlApi only, so it runs unchanged in the OSMesa context and (later)
// in the editor's GLFW window. World space is the glTF one: metres, +Y up.
#include <array>
#include <cstdint>
#include <memory>

#include "core/status.h"
#include "core/types.h"
#include "render/gl_api.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"

namespace untangle::render {

// Looks at `target` from `distance` away; yaw turns about +Y (0: the camera on +Z looking
// towards -Z, i.e. at the front of a glTF character), pitch raises the camera (radians, clamped
// to +-89 degrees so the up vector stays defined).
struct OrbitCamera {
  Vec3 target = Vec3::Zero();
  double yaw = 0.0;
  double pitch = 0.0;
  double distance = 3.0;
  double fov_y = 40.0 * kDegToRad;  // vertical field of view, radians
  double near_plane = 0.05;
  double far_plane = 100.0;
  // Orthographic (numpad 5): parallel rays; the view at `target` is as tall as the perspective
  // view's there, so toggling keeps the framing.
  bool orthographic = false;

  Vec3 eye() const;
  Mat4 view() const;
  Mat4 projection(double aspect) const;  // aspect = width / height
};

// Pixel coordinates (x right, y down, origin at the image's top-left corner) of a world point.
Eigen::Vector2d project_to_pixel(const OrbitCamera& camera, int width, int height, const Vec3& world);

// A camera at (yaw, pitch) that keeps every capsule of the pose in view.
OrbitCamera frame_body(const rig::Body& body, const rig::JointFrames& frames, double yaw, double pitch);

// The lowest point of any capsule (world y): where the floor goes so the feet stand on it.
double lowest_point(const rig::Body& body, const rig::JointFrames& frames);

struct SceneStyle {
  // 8-bit so that a cleared pixel is exactly this value (tests compare against it).
  std::array<std::uint8_t, 3> background = {46, 52, 62};
  Vec3 floor_color{0.24, 0.26, 0.30};
  Vec3 grid_color{0.42, 0.45, 0.50};
  Vec3 capsule_color{0.86, 0.66, 0.50};
  Vec3 light_direction{0.45, 0.8, 0.55};  // towards the light; normalised when drawn
  bool draw_floor = true;
  double floor_height = 0.0;  // world y of the floor plane
  double grid_spacing = 0.25; // metres between minor lines
  double floor_extent = 6.0;  // half the side of the drawn floor square, metres
};

class SceneRenderer {
 public:
  // Compiles the embedded shaders and builds the meshes; the context `gl` was loaded from must
  // be current, and stay current for every later call (and the destructor).
  static StatusOr<std::unique_ptr<SceneRenderer>> create(const GlApi& gl);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Clears the width x height viewport and draws floor and capsules. Fails only on a GL error.
  Status draw(const rig::Body& body, const rig::JointFrames& frames, const OrbitCamera& camera,
              const SceneStyle& style, int width, int height);

  // The two halves of draw(), for callers that add more to the frame (the editor's skinned mesh,
  // overlays, ghosts): clear + floor, then capsules in one colour; alpha < 1 blends them (ghosts).
  void begin_frame(const OrbitCamera& camera, const SceneStyle& style, int width, int height);
  void draw_capsules(const rig::Body& body, const rig::JointFrames& frames, const OrbitCamera& camera,
                     const SceneStyle& style, int width, int height, const Vec3& color, double alpha);

 private:
  explicit SceneRenderer(const GlApi& gl) : gl_(gl) {}
  Status init();

  GlApi gl_;
  GLuint capsule_program_ = 0;
  GLuint floor_program_ = 0;
  GLuint capsule_vao_ = 0, capsule_vbo_ = 0, capsule_ibo_ = 0;
  GLsizei capsule_index_count_ = 0;
  GLuint floor_vao_ = 0, floor_vbo_ = 0;
};

}  // namespace untangle::render

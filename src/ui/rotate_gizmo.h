#pragma once
// The rotate gizmo's geometry, without ImGui or GL: three rings around the selected joint, one per
// joint coordinate (x, y, z), each in the plane perpendicular to that coordinate's world axis
// (JointFrames::axes), a fixed number of pixels across whatever the zoom. It picks the ring under
// the mouse and turns mouse motion into an angle about the ring's axis (right-handed, so a
// positive angle is a positive change of the coordinate). The viewport draws and drives it; tests
// drive it with pixels.
#include <array>
#include <vector>

#include "core/types.h"
#include "render/scene_renderer.h"

namespace untangle::ui {

class RotateGizmo {
 public:
  static constexpr double kRadiusPixels = 72.0;  // on screen, at the joint's depth
  static constexpr double kPickPixels = 7.0;     // how close to a ring the mouse must be

  // Places the gizmo for this frame. axes: column a is the world axis of coordinate a.
  // enabled[a] false hides ring a (a locked coordinate): it is neither drawn nor picked.
  void place(const Vec3& center, const Mat3& axes, const render::OrbitCamera& camera, int width, int height,
             const std::array<bool, 3>& enabled = {true, true, true});

  const Vec3& center() const { return center_; }
  Vec3 axis(int a) const { return axes_.col(a); }
  double radius() const { return radius_; }  // world metres
  bool enabled(int a) const { return enabled_[a]; }

  // n points around ring a (world), the first at angle 0 of the ring's (u, v) basis.
  std::vector<Vec3> ring_points(int a, int n = 72) const;
  // Whether a world point of a ring lies on the half facing the camera (the other is drawn dim).
  bool faces_camera(const Vec3& point) const;
  Eigen::Vector2d to_pixel(const Vec3& world) const;

  // The ring under the mouse (pixels), or -1. The nearest ring wins; the front half of a ring is
  // preferred over a back half at the same distance.
  int pick(const Eigen::Vector2d& mouse) const;

  // A drag along ring a, starting with the mouse at `mouse`.
  void begin(int a, const Eigen::Vector2d& mouse);
  // The angle (radians) the mouse has turned the ring since the last begin/drag call.
  double drag(const Eigen::Vector2d& mouse);
  void end() { active_ = -1; }
  int active() const { return active_; }
  double total_angle() const { return total_; }  // since begin
  // Where on the active ring the drag is now (world): the viewport draws a spoke to it.
  Vec3 grab_point() const { return center_ + radius_ * grab_dir_; }

 private:
  // Unit vector in ring a's plane from the centre toward the mouse ray, when the ring is seen
  // open enough for the ray-plane hit to be stable; false when seen edge-on.
  bool plane_direction(int a, const Eigen::Vector2d& mouse, Vec3* dir) const;
  void basis(int a, Vec3* u, Vec3* v) const;

  Vec3 center_ = Vec3::Zero();
  Mat3 axes_ = Mat3::Identity();
  std::array<bool, 3> enabled_ = {true, true, true};
  render::OrbitCamera camera_;
  int width_ = 1, height_ = 1;
  double radius_ = 0.1;

  int active_ = -1;
  bool planar_ = true;            // this drag measures angles in the ring's plane (else along the tangent)
  Vec3 grab_dir_ = Vec3::UnitX();  // unit, in the ring's plane
  Eigen::Vector2d last_mouse_ = Eigen::Vector2d::Zero();
  double total_ = 0.0;
};

}  // namespace untangle::ui

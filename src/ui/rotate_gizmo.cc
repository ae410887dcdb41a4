#include "ui/rotate_gizmo.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/picking.h"

namespace untangle::ui {
namespace {

// Below this |cos| between the ring's axis and the view direction the ring is nearly edge-on and
// the ray-plane hit swings wildly: the drag then follows the ring's screen tangent instead.
constexpr double kEdgeOnCos = 0.3;

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

void RotateGizmo::place(const Vec3& center, const Mat3& axes, const render::OrbitCamera& camera, int width,
                        int height, const std::array<bool, 3>& enabled) {
  center_ = center;
  for (int a = 0; a < 3; ++a) axes_.col(a) = axes.col(a).normalized();
  enabled_ = enabled;
  camera_ = camera;
  width_ = std::max(width, 1);
  height_ = std::max(height, 1);
  // A world length that covers kRadiusPixels at the centre's depth.
  const Vec3 eye = camera.eye();
  const Vec3 forward = (camera.target - eye).normalized();
  // Orthographic, a pixel covers the same length at every depth: the target's.
  const double depth = camera.orthographic ? camera.distance
                                           : std::max((center - eye).dot(forward), camera.near_plane);
  radius_ = kRadiusPixels * 2.0 * depth * std::tan(0.5 * camera.fov_y) / height_;
}

void RotateGizmo::basis(int a, Vec3* u, Vec3* v) const {
  const Vec3 n = axes_.col(a);
  // Any unit vector perpendicular to n, then v = n x u so that (u, v, n) is right-handed.
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  *u = (helper - helper.dot(n) * n).normalized();
  *v = n.cross(*u);
}

std::vector<Vec3> RotateGizmo::ring_points(int a, int n) const {
  Vec3 u, v;
  basis(a, &u, &v);
  std::vector<Vec3> points(n);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * kPi * i / n;
    points[i] = center_ + radius_ * (std::cos(t) * u + std::sin(t) * v);
  }
  return points;
}

bool RotateGizmo::faces_camera(const Vec3& point) const {
  return (point - center_).dot(camera_.eye() - center_) >= 0.0;
}

Eigen::Vector2d RotateGizmo::to_pixel(const Vec3& world) const {
  return render::project_to_pixel(camera_, width_, height_, world);
}

int RotateGizmo::pick(const Eigen::Vector2d& mouse) const {
  int best = -1;
  double best_score = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (!enabled_[a]) continue;
    const std::vector<Vec3> points = ring_points(a);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec3& p = points[i];
      const Vec3& q = points[(i + 1) % points.size()];
      const double d = segment_distance(mouse, to_pixel(p), to_pixel(q));
      if (d > kPickPixels) continue;
      // The back half lies behind the joint: at equal distance the front half is the one meant.
      const double score = d + (faces_camera(0.5 * (p + q)) ? 0.0 : 2.5);
      if (score < best_score) best_score = score, best = a;
    }
  }
  return best;
}

bool RotateGizmo::plane_direction(int a, const Eigen::Vector2d& mouse, Vec3* dir) const {
  const Ray ray = camera_ray(camera_, width_, height_, mouse);
  const Vec3 n = axes_.col(a);
  const double denom = ray.direction.dot(n);
  if (std::abs(denom) < kEdgeOnCos) return false;
  const double t = (center_ - ray.origin).dot(n) / denom;
  const Vec3 w = ray.origin + t * ray.direction - center_;
  const Vec3 in_plane = w - w.dot(n) * n;
  if (in_plane.norm() < 1e-9) return false;
  *dir = in_plane.normalized();
  return true;
}

void RotateGizmo::begin(int a, const Eigen::Vector2d& mouse) {
  if (a < 0 || a > 2) return;
  active_ = a;
  total_ = 0.0;
  last_mouse_ = mouse;
  Vec3 dir;
  planar_ = plane_direction(a, mouse, &dir);
  if (!planar_) {
    // Edge-on: grab the ring point nearest the mouse on screen; motion along its screen tangent turns.
    const std::vector<Vec3> points = ring_points(a);
    double best = std::numeric_limits<double>::infinity();
    for (const Vec3& p : points) {
      const double d = (to_pixel(p) - mouse).norm() + (faces_camera(p) ? 0.0 : 2.5);
      if (d < best) best = d, dir = (p - center_).normalized();
    }
  }
  grab_dir_ = dir;
}

double RotateGizmo::drag(const Eigen::Vector2d& mouse) {
  if (active_ < 0) return 0.0;
  const Vec3 n = axes_.col(active_);
  double angle = 0.0;
  Vec3 dir;
  if (planar_ && plane_direction(active_, mouse, &dir)) {
    // Signed angle about n from the last direction to this one.
    angle = std::atan2(grab_dir_.cross(dir).dot(n), grab_dir_.dot(dir));
    grab_dir_ = dir;
  } else {
    // Along the screen tangent of the grabbed point: the pixels one radian moves it.
    const Vec3 p = center_ + radius_ * grab_dir_;
    const Vec3 tangent = n.cross(grab_dir_);
    const double h = 0.05;
    const Eigen::Vector2d screen = (to_pixel(p + radius_ * h * tangent) - to_pixel(p)) / h;
    // A grabbed point moving toward or away from the eye barely moves on screen: use at least the
    // ring's screen radius per radian so the turn stays controllable.
    const double per_radian = std::max(screen.norm(), 0.5 * kRadiusPixels);
    const Eigen::Vector2d along = screen.norm() > 1e-9 ? Eigen::Vector2d(screen / screen.norm())
                                                       : Eigen::Vector2d(1.0, 0.0);
    angle = (mouse - last_mouse_).dot(along) / per_radian;
    grab_dir_ = Eigen::AngleAxisd(angle, n) * grab_dir_;
  }
  last_mouse_ = mouse;
  total_ += angle;
  return angle;
}

}  // namespace untangle::ui

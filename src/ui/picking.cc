#include "ui/picking.h"

#include <cmath>
#include <limits>

namespace untangle::ui {

Ray camera_ray(const render::OrbitCamera& camera, int width, int height, const Eigen::Vector2d& pixel) {
  const Mat4 inverse = (camera.projection(double(width) / height) * camera.view()).inverse();
  const double x = 2.0 * pixel.x() / width - 1.0, y = 1.0 - 2.0 * pixel.y() / height;
  const Vec4 near_h = inverse * Vec4(x, y, -1.0, 1.0), far_h = inverse * Vec4(x, y, 1.0, 1.0);
  Ray ray;
  ray.origin = near_h.head<3>() / near_h.w();
  ray.direction = (far_h.head<3>() / far_h.w() - ray.origin).normalized();
  return ray;
}

namespace {

double ray_sphere(const Ray& ray, const Vec3& center, double radius) {
  const Vec3 oc = ray.origin - center;
  const double b = oc.dot(ray.direction), c = oc.squaredNorm() - radius * radius;
  const double disc = b * b - c;
  if (disc < 0.0) return -1.0;
  const double t = -b - std::sqrt(disc);
  return t >= 0.0 ? t : (-b + std::sqrt(disc) >= 0.0 ? 0.0 : -1.0);
}

}  // namespace

double ray_capsule(const Ray& ray, const Vec3& a, const Vec3& b, double radius) {
  // Infinite cylinder around the axis, clipped to the segment; the end caps are spheres.
  double best = std::numeric_limits<double>::infinity();
  const Vec3 axis = b - a;
  const double len2 = axis.squaredNorm();
  if (len2 > 1e-12) {
    const Vec3 w = axis / std::sqrt(len2);
    const Vec3 d = ray.direction - ray.direction.dot(w) * w;
    const Vec3 o = (ray.origin - a) - (ray.origin - a).dot(w) * w;
    const double qa = d.squaredNorm(), qb = 2.0 * o.dot(d), qc = o.squaredNorm() - radius * radius;
    const double disc = qb * qb - 4.0 * qa * qc;
    if (qa > 1e-12 && disc >= 0.0) {
      const double t = (-qb - std::sqrt(disc)) / (2.0 * qa);
      const double s = (ray.origin + t * ray.direction - a).dot(w);
      if (t >= 0.0 && s >= 0.0 && s * s <= len2) best = t;
    }
  }
  for (const Vec3& end : {a, b}) {
    const double t = ray_sphere(ray, end, radius);
    if (t >= 0.0) best = std::min(best, t);
  }
  return std::isfinite(best) ? best : -1.0;
}

int pick_joint(const Ray& ray, const rig::Body& body, const rig::JointFrames& frames, double joint_radius) {
  double best = std::numeric_limits<double>::infinity();
  int picked = -1;
  // Joint dots first: they are what a user aims at. Among dots the ray passes through, the one whose
  // centre it passes nearest, not the first along it: where dots overlap (a hand and its finger
  // roots, a few centimetres apart on a Mixamo rig) a click on the hand's dot picks the hand.
  double nearest = std::numeric_limits<double>::infinity();
  for (int j = 0; j < int(frames.position.size()); ++j) {
    const double t = ray_sphere(ray, frames.position[j], joint_radius);
    if (t < 0.0) continue;
    const Vec3 offset = frames.position[j] - ray.origin;
    const double miss = (offset - offset.dot(ray.direction) * ray.direction).norm();
    if (miss < nearest || (miss == nearest && t < best)) nearest = miss, best = t, picked = j;
  }
  if (picked >= 0) return picked;
  for (const rig::Segment& s : body.segments) {
    const Vec3 a = rig::segment_start(frames, s), b = rig::segment_end(frames, s);
    const double t = ray_capsule(ray, a, b, s.radius);
    if (t < 0.0 || t >= best) continue;
    best = t;
    const Vec3 hit = ray.origin + t * ray.direction;
    picked = s.child < 0 || (hit - a).squaredNorm() <= (hit - b).squaredNorm() ? s.joint : s.child;
  }
  return picked;
}

Vec3 view_plane_point(const Ray& ray, const render::OrbitCamera& camera, const Vec3& point) {
  const Vec3 normal = (camera.target - camera.eye()).normalized();
  const double denom = ray.direction.dot(normal);
  if (std::abs(denom) < 1e-9) return point;
  const double t = (point - ray.origin).dot(normal) / denom;
  return ray.origin + t * ray.direction;
}

}  // namespace untangle::ui

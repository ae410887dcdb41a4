#pragma once
// Viewport picking: a ray through a pixel, and the joint it selects (ray-capsule and ray-joint
// tests), so a click on a forearm picks the nearer of its two joints.
#include "core/types.h"
#include "render/scene_renderer.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"

namespace untangle::ui {

struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();  // unit
};

// pixel: x right, y down, origin top-left (ImGui's mouse coordinates).
Ray camera_ray(const render::OrbitCamera& camera, int width, int height, const Eigen::Vector2d& pixel);

// Ray parameter of the first hit with the capsule (a, b, radius), or a negative value for a miss.
double ray_capsule(const Ray& ray, const Vec3& a, const Vec3& b, double radius);

// The joint the ray selects, or -1: among the joint spheres it passes through (radius
// joint_radius), the one whose centre it passes nearest; else the nearest capsule it hits, which
// selects whichever of its two joints is nearer the hit point.
int pick_joint(const Ray& ray, const rig::Body& body, const rig::JointFrames& frames, double joint_radius);

// Where the ray meets the plane through `point` facing the camera (view-plane dragging).
Vec3 view_plane_point(const Ray& ray, const render::OrbitCamera& camera, const Vec3& point);

}  // namespace untangle::ui

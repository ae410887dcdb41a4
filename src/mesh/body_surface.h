#pragma once
// The body surface of a capsule skeleton, built with VTK: a smooth union of the capsules' distance
// fields (blended where limbs meet, so elbows and shoulders are not creased), sampled on a grid,
// contoured, smoothed and decimated. VTK stays inside body_surface.cc.
#include <array>
#include <vector>

#include "core/types.h"

namespace untangle::mesh {

struct Capsule {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  double radius = 0.0;
};

struct SurfaceMesh {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  int contour_triangles = 0;  // straight out of the contour, before smoothing and decimation
};

struct SurfaceOptions {
  double voxel = 0.008;          // grid spacing (metres): under a quarter of the thinnest radius
  double blend = 0.03;           // smooth-union width (metres) at joints
  int smoothing_iterations = 20;  // windowed-sinc
  double pass_band = 0.05;
  int target_triangles = 4000;   // after decimation
};

// Closed triangle surface of the capsules (largest connected piece only).
SurfaceMesh capsule_surface(const std::vector<Capsule>& capsules, const SurfaceOptions& options = {});

// Signed distance of p to the smooth union (negative inside): the field the surface contours.
double capsule_field(const std::vector<Capsule>& capsules, double blend, const Vec3& p);

}  // namespace untangle::mesh

// The capsule shells: a pole, `rings` latitude rings over each hemisphere, the two rings the
// cylinder joins, the other pole; triangles wound outward.
#include "mesh/capsule_mesh.h"

#include <cmath>

namespace untangle::mesh {

namespace {

constexpr double kPi = 3.14159265358979323846;

void add_shell(const Vec3& a, const Vec3& b, double radius, int joint, int sides, int rings, CharacterModel& model) {
  const Vec3 axis = (b - a).normalized();
  const Vec3 ref = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = axis.cross(ref).normalized(), v = axis.cross(u);
  rig::SkinMesh& skin = model.skin;
  const int first = static_cast<int>(skin.positions.size());
  auto add = [&](const Vec3& centre, const Vec3& normal) {
    skin.positions.push_back(centre + radius * normal);
    model.normals.push_back(normal);
    skin.joints.push_back({joint, 0, 0, 0});
    skin.weights.push_back(Vec4(1, 0, 0, 0));
  };
  add(a, -axis);
  // Latitudes from the bottom pole (-pi/2) to the top one (pi/2); the equator is doubled, once
  // at each end of the cylinder.
  const int latitudes = 2 * rings;
  for (int k = 1; k <= latitudes; ++k) {
    const bool top = k > rings;
    const double phi = -kPi / 2 + kPi / 2 * (top ? k - 1 : k) / rings;
    for (int s = 0; s < sides; ++s) {
      const double theta = 2 * kPi * s / sides;
      const Vec3 around = std::cos(theta) * u + std::sin(theta) * v;
      add(top ? b : a, std::cos(phi) * around + std::sin(phi) * axis);
    }
  }
  add(b, axis);
  const int last = static_cast<int>(skin.positions.size()) - 1;
  auto ring = [&](int k, int s) { return first + 1 + (k - 1) * sides + (s % sides); };
  for (int s = 0; s < sides; ++s) skin.triangles.push_back({first, ring(1, s + 1), ring(1, s)});
  for (int k = 1; k < latitudes; ++k)
    for (int s = 0; s < sides; ++s) {
      skin.triangles.push_back({ring(k, s), ring(k, s + 1), ring(k + 1, s + 1)});
      skin.triangles.push_back({ring(k, s), ring(k + 1, s + 1), ring(k + 1, s)});
    }
  for (int s = 0; s < sides; ++s) skin.triangles.push_back({last, ring(latitudes, s), ring(latitudes, s + 1)});
}

}  // namespace

void add_capsule_skin(CharacterModel& model, int sides, int rings) {
  const std::vector<Vec3> p = rest_positions(model.joints);
  std::vector<Mat3> r(model.joints.size());
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const rig::Joint& joint = model.joints[j];
    r[j] = (joint.parent >= 0 ? r[joint.parent] : Mat3::Identity()) * joint.rest.toRotationMatrix();
    if (joint.parent >= 0 && joint.radius > 0.0 && (p[j] - p[joint.parent]).norm() > kMinShellLength)
      add_shell(p[joint.parent], p[j], joint.radius, joint.parent, sides, rings, model);
    if (joint.tip_radius > 0.0 && joint.tip.norm() > kMinShellLength)
      add_shell(p[j], p[j] + r[j] * joint.tip, joint.tip_radius, static_cast<int>(j), sides, rings, model);
  }
}

}  // namespace untangle::mesh

#include "mesh/capsule_fit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rig/forward_kinematics.h"

namespace untangle::mesh {
namespace {

rig::Joint joint(const std::string& name, int parent, const Vec3& offset) {
  rig::Joint j;
  j.name = name;
  j.parent = parent;
  j.offset = offset;
  return j;
}

// A ring-stacked cylinder of `radius` around [a, b], every vertex weighted fully to `owner`.
void add_cylinder(rig::SkinMesh& skin, const Vec3& a, const Vec3& b, double radius, int owner, int rings = 20,
                  int around = 24) {
  const Vec3 axis = (b - a).normalized();
  const Vec3 u = axis.unitOrthogonal(), v = axis.cross(u);
  for (int r = 0; r < rings; ++r) {
    const double t = (r + 0.5) / rings;
    for (int k = 0; k < around; ++k) {
      const double phi = 2.0 * kPi * k / around;
      skin.positions.push_back(a + t * (b - a) + radius * (std::cos(phi) * u + std::sin(phi) * v));
      skin.joints.push_back({owner, 0, 0, 0});
      skin.weights.push_back(Vec4(1, 0, 0, 0));
    }
  }
}

// Root at the origin, one 1 m bone up to "Elbow", a 0.5 m bone on to "Wrist".
rig::Skeleton chain() {
  return rig::Skeleton({joint("Root", -1, Vec3::Zero()), joint("Elbow", 0, Vec3(0, 1, 0)), joint("Wrist", 1, Vec3(0, 0.5, 0))},
                       Eigen::Isometry3d::Identity());
}

TEST(CapsuleFit, CylinderAroundABoneGivesItsRadius) {
  const rig::Skeleton s = chain();
  rig::SkinMesh skin;
  add_cylinder(skin, Vec3(0, 0, 0), Vec3(0, 1, 0), 0.1, 0);
  add_cylinder(skin, Vec3(0, 1, 0), Vec3(0, 1.5, 0), 0.04, 1);
  std::vector<std::string> notes;
  const std::vector<double> r = fit_capsule_radii(s, skin, &notes);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0], -1.0);  // the root ends no segment
  EXPECT_NEAR(r[1], 0.1, 0.01);
  EXPECT_NEAR(r[2], 0.04, 0.004);
}

TEST(CapsuleFit, WorksInAFrameThatIsNotTheWorld) {
  // The same chain turned and moved by its root frame and a rest rotation: radii must not change.
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.rotate(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  frame.pretranslate(Vec3(0.3, -2.0, 5.0));
  std::vector<rig::Joint> joints = {joint("Root", -1, Vec3(0, 1, 0)), joint("Elbow", 0, Vec3(0, 1, 0)),
                                    joint("Wrist", 1, Vec3(0, 0.5, 0))};
  joints[1].rest = Quat(Eigen::AngleAxisd(0.5, Vec3::UnitZ()));
  const rig::Skeleton s(joints, frame);
  const std::vector<Vec3> p = rig::joint_positions(s, rig::rest_pose(s));
  rig::SkinMesh skin;
  add_cylinder(skin, p[0], p[1], 0.12, 0);
  add_cylinder(skin, p[1], p[2], 0.05, 1);
  const std::vector<double> r = fit_capsule_radii(s, skin, nullptr);
  EXPECT_NEAR(r[1], 0.12, 0.012);
  EXPECT_NEAR(r[2], 0.05, 0.005);
}

TEST(CapsuleFit, SiblingSegmentsEachGetTheNearestVertices) {
  // A hip with two legs of different thickness, all skin weighted to the hip.
  const rig::Skeleton s({joint("Hips", -1, Vec3::Zero()), joint("Left", 0, Vec3(0.6, -0.4, 0)),
                         joint("Right", 0, Vec3(-0.6, -0.4, 0))},
                        Eigen::Isometry3d::Identity());
  rig::SkinMesh skin;
  add_cylinder(skin, Vec3::Zero(), Vec3(0.6, -0.4, 0), 0.08, 0);
  add_cylinder(skin, Vec3::Zero(), Vec3(-0.6, -0.4, 0), 0.05, 0);
  const std::vector<double> r = fit_capsule_radii(s, skin, nullptr);
  EXPECT_NEAR(r[1], 0.08, 0.008);
  EXPECT_NEAR(r[2], 0.05, 0.005);
}

TEST(CapsuleFit, IgnoresVerticesPastTheSegmentEndsAndBlendedOnes) {
  const rig::Skeleton s = chain();
  rig::SkinMesh skin;
  add_cylinder(skin, Vec3(0, 0, 0), Vec3(0, 1, 0), 0.1, 0);
  // A fat blob below the root (projects before the segment) and one weighted half-half.
  add_cylinder(skin, Vec3(0, -0.5, 0), Vec3(0, -0.1, 0), 0.4, 0);
  rig::SkinMesh blended;
  add_cylinder(blended, Vec3(0, 0, 0), Vec3(0, 1, 0), 0.45, 0);
  for (size_t v = 0; v < blended.positions.size(); ++v) {
    skin.positions.push_back(blended.positions[v]);
    skin.joints.push_back({0, 1, 0, 0});
    skin.weights.push_back(Vec4(0.45, 0.45, 0.1, 0));  // no joint dominates
  }
  const std::vector<double> r = fit_capsule_radii(s, skin, nullptr);
  EXPECT_NEAR(r[1], 0.1, 0.01);
}

TEST(CapsuleFit, ClampsToTheAllowedRange) {
  const rig::Skeleton s = chain();
  rig::SkinMesh skin;
  add_cylinder(skin, Vec3(0, 0, 0), Vec3(0, 1, 0), 2.0, 0);     // fatter than half its 1 m length
  add_cylinder(skin, Vec3(0, 1, 0), Vec3(0, 1.5, 0), 0.001, 1);  // thinner than 5 mm
  std::vector<std::string> notes;
  const std::vector<double> r = fit_capsule_radii(s, skin, &notes);
  EXPECT_DOUBLE_EQ(r[1], kMaxRadiusPerLength * 1.0);
  EXPECT_DOUBLE_EQ(r[2], kMinFittedRadius);
  EXPECT_EQ(notes.size(), 2u);
}

TEST(CapsuleFit, UnsupportedSegmentsGetMinusOneAndANote) {
  const rig::Skeleton s = chain();
  rig::SkinMesh skin;
  add_cylinder(skin, Vec3(0, 0, 0), Vec3(0, 1, 0), 0.1, 0);
  std::vector<std::string> notes;
  const std::vector<double> r = fit_capsule_radii(s, skin, &notes);
  EXPECT_GT(r[1], 0.0);
  EXPECT_EQ(r[2], -1.0);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("Wrist"), std::string::npos);
  EXPECT_EQ(fit_capsule_radii(s, rig::SkinMesh{}, nullptr), std::vector<double>(3, -1.0));
}

TEST(CapsuleFit, RobustToAFewStrayVertices) {
  // 5% of the vertices far out (a neighbouring limb's skin with the same dominant joint) must not
  // move a quantile-based radius much.
  const rig::Skeleton s = chain();
  rig::SkinMesh skin;
  add_cylinder(skin, Vec3(0, 0, 0), Vec3(0, 1, 0), 0.1, 0);
  const size_t n = skin.positions.size();
  for (size_t v = 0; v < n / 20; ++v) {
    skin.positions.push_back(Vec3(0.35, 0.5, 0));
    skin.joints.push_back({0, 0, 0, 0});
    skin.weights.push_back(Vec4(1, 0, 0, 0));
  }
  const std::vector<double> r = fit_capsule_radii(s, skin, nullptr);
  EXPECT_NEAR(r[1], 0.1, 0.01);
}

}  // namespace
}  // namespace untangle::mesh

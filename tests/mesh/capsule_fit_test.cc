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

TEST(CapsuleFit, FollowsAFatSkinAndFloorsAThinOne) {
  // A torso is far wider than its spine segments are long: the radius follows the skin, however
  // fat against the segment's length; only a thread-thin one is raised to the floor.
  const rig::Skeleton s = chain();
  rig::SkinMesh skin;
  add_cylinder(skin, Vec3(0, 0, 0), Vec3(0, 1, 0), 0.8, 0);      // wider than the 1 m bone is long
  add_cylinder(skin, Vec3(0, 1, 0), Vec3(0, 1.5, 0), 0.001, 1);  // thinner than 5 mm
  const std::vector<double> r = fit_capsule_radii(s, skin, nullptr);
  EXPECT_NEAR(r[1], 0.8, 0.01);
  EXPECT_DOUBLE_EQ(r[2], kMinFittedRadius);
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

// A triangulated open tube of `radius` around [a + t0 (b - a), a + t1 (b - a)]: `rings` rings of
// `around` vertices (ends included), quads split in two, every vertex weighted fully to `owner`.
void add_tube(rig::SkinMesh& skin, const Vec3& a, const Vec3& b, double t0, double t1, double radius, int owner,
              int rings, int around) {
  const Vec3 axis = (b - a).normalized();
  const Vec3 u = axis.unitOrthogonal(), v = axis.cross(u);
  const int first = static_cast<int>(skin.positions.size());
  for (int r = 0; r < rings; ++r) {
    const double t = t0 + (t1 - t0) * r / (rings - 1);
    for (int k = 0; k < around; ++k) {
      const double phi = 2.0 * kPi * k / around;
      skin.positions.push_back(a + t * (b - a) + radius * (std::cos(phi) * u + std::sin(phi) * v));
      skin.joints.push_back({owner, 0, 0, 0});
      skin.weights.push_back(Vec4(1, 0, 0, 0));
    }
  }
  auto at = [&](int r, int k) { return first + r * around + (k % around); };
  for (int r = 0; r + 1 < rings; ++r)
    for (int k = 0; k < around; ++k) {
      skin.triangles.push_back({at(r, k), at(r, k + 1), at(r + 1, k + 1)});
      skin.triangles.push_back({at(r, k), at(r + 1, k + 1), at(r + 1, k)});
    }
}

TEST(CapsuleFit, RingAreasOfATubeSumToItsSurface) {
  rig::SkinMesh skin;
  add_tube(skin, Vec3::Zero(), Vec3(0, 1, 0), 0.0, 1.0, 0.1, 0, 21, 48);
  skin.positions.push_back(Vec3(5, 5, 5));  // on no triangle
  skin.joints.push_back({0, 0, 0, 0});
  skin.weights.push_back(Vec4(1, 0, 0, 0));
  const std::vector<double> area = vertex_ring_areas(skin);
  ASSERT_EQ(area.size(), skin.positions.size());
  double total = 0.0;
  for (const double a : area) total += a;
  // The lateral area of the inscribed 48-gon prism: 48 sides of width 2 r sin(pi / 48), 1 m long.
  const double prism = 48.0 * 2.0 * 0.1 * std::sin(kPi / 48.0) * 1.0;
  EXPECT_NEAR(total, prism, 1e-9);
  EXPECT_EQ(area.back(), 0.0);
  EXPECT_TRUE(vertex_ring_areas(rig::SkinMesh{}).empty());
}

TEST(CapsuleFit, NonManifoldSkinIsCountedNotPrinted) {
  // Three triangles on the edge 0-1: the surface takes two (one on each side of the edge) and
  // refuses the third (a "complex edge", which a mesh library would report on stderr).
  rig::SkinMesh skin;
  skin.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0), Vec3(0.5, -1, 0), Vec3(0.5, 0, 1)};
  for (size_t v = 0; v < skin.positions.size(); ++v) {
    skin.joints.push_back({0, 0, 0, 0});
    skin.weights.push_back(Vec4(1, 0, 0, 0));
  }
  skin.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  int refused = -1;
  testing::internal::CaptureStderr();
  const std::vector<double> area = vertex_ring_areas(skin, &refused);
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "");
  EXPECT_EQ(refused, 1);
  ASSERT_EQ(area.size(), 5u);
  EXPECT_NEAR(area[0] + area[1] + area[2] + area[3] + area[4], 1.0, 1e-12) << "two unit-area triangles, the third left out";
  EXPECT_EQ(area[4], 0.0);

  // The fit passes the count on; a manifold skin refuses none.
  refused = -1;
  testing::internal::CaptureStderr();
  fit_capsule_radii_area_weighted(chain(), skin, nullptr, &refused);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(refused, 1);
  skin.triangles.pop_back();
  vertex_ring_areas(skin, &refused);
  EXPECT_EQ(refused, 0);
}

// Five unit-ish vertices: 0 at the centre of a square fan over 1..4, and 5 off to the side.
rig::SkinMesh square_fan() {
  rig::SkinMesh skin;
  skin.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1)};
  for (size_t v = 0; v < skin.positions.size(); ++v) {
    skin.joints.push_back({0, 0, 0, 0});
    skin.weights.push_back(Vec4(1, 0, 0, 0));
  }
  return skin;
}

TEST(CapsuleFit, AFaceAgainstItsNeighboursOrientationIsRefused) {
  // {0, 1, 2} runs 0->1; {0, 1, 4} runs 0->1 too, so it faces the other way across the shared edge.
  rig::SkinMesh skin = square_fan();
  skin.triangles = {{0, 1, 2}, {0, 1, 4}};
  int refused = -1;
  const std::vector<double> area = vertex_ring_areas(skin, &refused);
  EXPECT_EQ(refused, 1);
  ASSERT_EQ(area.size(), skin.positions.size());
  EXPECT_EQ(area[4], 0.0);
  // Turned round it is the neighbour on the other side, and is taken.
  skin.triangles = {{0, 1, 2}, {1, 0, 4}};
  vertex_ring_areas(skin, &refused);
  EXPECT_EQ(refused, 0);
}

TEST(CapsuleFit, AFaceAtACornerClosedAllRoundIsRefused) {
  // Four triangles close the fan round vertex 0; a fifth at 0 (to the vertex off the fan) would
  // pinch the surface there, and adds no area. Before the fan closes the same face is taken.
  rig::SkinMesh skin = square_fan();
  skin.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {0, 5, 1}};
  int refused = -1;
  std::vector<double> area = vertex_ring_areas(skin, &refused);
  EXPECT_EQ(refused, 1);
  ASSERT_EQ(area.size(), skin.positions.size());
  EXPECT_EQ(area[5], 0.0);
  EXPECT_NEAR(area[0], 4.0 * 0.5 / 3.0, 1e-12) << "a third of each of the fan's four half-unit triangles";
  skin.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 5, 4}};
  area = vertex_ring_areas(skin, &refused);
  EXPECT_EQ(refused, 0);
  EXPECT_GT(area[5], 0.0);
}

TEST(CapsuleFit, AFaceThatWouldPinchTwoFansIntoAnHourglassIsRefused) {
  // A fan of three triangles round vertex 0 (1-2-3-4) and a lone triangle 0-5-6 at the same vertex:
  // two open fans meet at 0, which a half-edge surface holds. Closing the first fan (0-4-1) would
  // leave a closed cone and the lone triangle pinched together at 0; joining the fans is fine.
  rig::SkinMesh skin = square_fan();
  skin.positions.push_back(Vec3(0, 0, -1));
  skin.joints.push_back({0, 0, 0, 0});
  skin.weights.push_back(Vec4(1, 0, 0, 0));
  skin.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 5, 6}, {0, 4, 1}};
  int refused = -1;
  std::vector<double> area = vertex_ring_areas(skin, &refused);
  EXPECT_EQ(refused, 1);
  EXPECT_NEAR(area[1], 0.5 / 3.0, 1e-12) << "only {0, 1, 2} weighs on vertex 1";
  // Without the lone triangle the same face closes the only fan, and is taken.
  skin.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}};
  vertex_ring_areas(skin, &refused);
  EXPECT_EQ(refused, 0);
  // Joining the lone triangle's fan to the first one (edge 0-4 to edge 0-5) is taken.
  skin.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 5, 6}, {0, 4, 5}};
  vertex_ring_areas(skin, &refused);
  EXPECT_EQ(refused, 0);
}

TEST(CapsuleFit, AreaWeightingIsNotFooledByDenseTessellation) {
  // A 1 m limb of radius 0.1 over 80% of its length, sparsely meshed, and a narrow 0.06 end (a
  // wrist) meshed twenty times more densely: by vertex count the narrow end is 95% of the skin, by
  // area 13%. The limb's radius is 0.1 (most of its surface is there); a plain vertex quantile
  // follows the dense vertices down to the wrist, the area-weighted one does not.
  const rig::Skeleton s = chain();
  rig::SkinMesh skin;
  add_tube(skin, Vec3::Zero(), Vec3(0, 1, 0), 0.0, 0.8, 0.1, 0, 9, 16);
  add_tube(skin, Vec3::Zero(), Vec3(0, 1, 0), 0.8, 0.99, 0.06, 0, 40, 64);
  const double plain = fit_capsule_radii(s, skin, nullptr)[1];
  const double weighted = fit_capsule_radii_area_weighted(s, skin, nullptr)[1];
  EXPECT_NEAR(weighted, 0.1, 0.005);  // within 5%
  EXPECT_LT(plain, 0.08);             // biased towards the dense wrist
}

TEST(CapsuleFit, AreaWeightedFitOfAnEvenMeshMatchesThePlainFit) {
  // Evenly tessellated: every vertex has the same ring area (the end rings half), so both fits
  // find the cylinder's radius; and without triangles the area fit is the plain fit.
  const rig::Skeleton s = chain();
  rig::SkinMesh skin;
  add_tube(skin, Vec3::Zero(), Vec3(0, 1, 0), 0.0, 0.99, 0.1, 0, 30, 24);
  add_tube(skin, Vec3(0, 1, 0), Vec3(0, 1.5, 0), 0.0, 0.99, 0.04, 1, 15, 24);
  const std::vector<double> r = fit_capsule_radii_area_weighted(s, skin, nullptr);
  EXPECT_NEAR(r[1], 0.1, 0.002);
  EXPECT_NEAR(r[2], 0.04, 0.001);
  rig::SkinMesh points = skin;
  points.triangles.clear();
  EXPECT_EQ(fit_capsule_radii_area_weighted(s, points, nullptr), fit_capsule_radii(s, points, nullptr));
}

}  // namespace
}  // namespace untangle::mesh

#include "mesh/skin_weld.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace untangle::mesh {
namespace {

void add_vertex(rig::SkinMesh& skin, const Vec3& p, std::array<int, 4> joints, const Vec4& weights) {
  skin.positions.push_back(p);
  skin.joints.push_back(joints);
  skin.weights.push_back(weights);
}

// A unit square of two triangles written the way a UV seam along its diagonal makes exporters
// write it: each triangle with its own three vertices.
rig::SkinMesh split_square() {
  rig::SkinMesh skin;
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(1, 1, 0), d(0, 1, 0);
  for (const Vec3& p : {a, b, c, a, c, d}) add_vertex(skin, p, {2, 0, 0, 0}, Vec4(1, 0, 0, 0));
  skin.triangles = {{0, 1, 2}, {3, 4, 5}};
  return skin;
}

TEST(SkinWeld, CopiesOfAVertexBecomeOne) {
  rig::SkinMesh skin = split_square();
  EXPECT_EQ(weld_coincident_vertices(skin), 2);
  ASSERT_EQ(skin.positions.size(), 4u);
  ASSERT_EQ(skin.triangles.size(), 2u);
  // The two triangles now share the diagonal's two vertices, each named by the same index.
  EXPECT_EQ(skin.triangles[0][0], skin.triangles[1][0]);
  EXPECT_EQ(skin.triangles[0][2], skin.triangles[1][1]);
  for (const auto& t : skin.triangles)
    for (const int v : t) EXPECT_LT(v, 4);
  EXPECT_EQ(weld_coincident_vertices(skin), 0) << "a welded skin has nothing left to weld";
}

TEST(SkinWeld, InfluencesInAnotherOrderAreTheSameInfluences) {
  rig::SkinMesh skin;
  add_vertex(skin, Vec3(0, 0, 0), {1, 2, 0, 0}, Vec4(0.75, 0.25, 0, 0));
  add_vertex(skin, Vec3(0, 0, 0), {2, 1, 7, 0}, Vec4(0.25, 0.75, 0, 0));  // joint 7 weighs nothing
  EXPECT_EQ(weld_coincident_vertices(skin), 1);
  EXPECT_EQ(skin.positions.size(), 1u);
}

TEST(SkinWeld, DifferentWeightsOrPositionsStayApart) {
  rig::SkinMesh skin = split_square();
  skin.weights[3] = Vec4(0.5, 0.5, 0, 0);  // the second copy of a: a garment's vertex over the body's
  skin.joints[3] = {2, 3, 0, 0};
  skin.positions[4].x() = std::nextafter(1.0, 2.0);  // the second copy of c, off by one float step
  EXPECT_EQ(weld_coincident_vertices(skin), 0);
  EXPECT_EQ(skin.positions.size(), 6u);
}

TEST(SkinWeld, VerticesAtNoFinitePositionAreLeftAlone) {
  rig::SkinMesh skin = split_square();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  skin.positions[0] = skin.positions[3] = Vec3(nan, 0, 0);
  EXPECT_EQ(weld_coincident_vertices(skin), 1) << "only c's copies";
  EXPECT_EQ(skin.positions.size(), 5u);
}

TEST(SkinWeld, TrianglesThatCollapseOrPointOutsideAreDropped) {
  rig::SkinMesh skin = split_square();
  skin.triangles.push_back({0, 3, 1});   // corners 0 and 3 are copies of one vertex
  skin.triangles.push_back({0, 1, 40});  // no vertex 40
  EXPECT_EQ(weld_coincident_vertices(skin), 2);
  EXPECT_EQ(skin.triangles.size(), 2u);
}

}  // namespace
}  // namespace untangle::mesh

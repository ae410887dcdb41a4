// The animation reader (src/io/animation_read.cc) through load_character: channels resampled on
// one time grid, the interpolation modes glTF has.
#include <gtest/gtest.h>

#include <cmath>

#include "glb_edit.h"
#include "io/character.h"
#include "rig/euler.h"
#include "rig/forward_kinematics.h"

namespace untangle::io {
namespace {

using test::bench;
using test::GltfParts;
using test::load_ok;

TEST(ReadAnimations, AHumanoidJointWithoutLimitsGetsHumanOnes) {
  // The file's limits win where it gives them; the one joint without gets a shoulder's range in an
  // anatomical frame, and the report says which and why.
  const test::TempDir tmp("free");
  const std::string& dir = tmp.path;
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  parts.json["nodes"][parts.node("LeftArm")]["extras"].erase("limits_deg");
  parts.write_glb(dir + "/free.glb");
  const Character c = load_ok(dir + "/free.glb"), bench_rig = load_ok(bench("rig.glb"));
  const rig::Joint& arm = c.skeleton.joint(c.skeleton.find("LeftArm"));
  EXPECT_TRUE(arm.has_limits);
  EXPECT_FALSE(arm.axes.isApprox(Quat::Identity()));
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(arm.limits[k].lo) && std::isfinite(arm.limits[k].hi));
  const rig::Joint& other = c.skeleton.joint(c.skeleton.find("RightArm"));
  const rig::Joint& given = bench_rig.skeleton.joint(bench_rig.skeleton.find("RightArm"));
  for (int k = 0; k < 3; ++k) EXPECT_EQ(other.limits[k].lo, given.limits[k].lo);
  EXPECT_TRUE(other.axes.isApprox(Quat::Identity()));
  bool reported = false;
  for (const std::string& line : c.limit_report) reported = reported || line.rfind("LeftArm:", 0) == 0;
  EXPECT_TRUE(reported);
}

TEST(ReadAnimations, AnimationChannelsAreResampledOnOneGrid) {
  // Spine keyed at 0 and 1 s (LINEAR), LeftArm at 0, 0.5 and 1 s: the grid is {0, 0.5, 1} and
  // Spine at 0.5 s is the slerp midpoint.
  const test::TempDir tmp("anim");
  const std::string& dir = tmp.path;
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  const Quat a = Quat::Identity(), b(Eigen::AngleAxisd(1.0, Vec3::UnitX()));
  const Quat c(Eigen::AngleAxisd(0.4, Vec3::UnitZ()));
  const int t2 = parts.add_float_accessor({0.f, 1.f}, "SCALAR", true);
  const int t3 = parts.add_float_accessor({0.f, 0.5f, 1.f}, "SCALAR", true);
  auto quats = [](std::vector<Quat> qs) {
    std::vector<float> v;
    for (const Quat& q : qs)
      for (const double c : {q.x(), q.y(), q.z(), q.w()}) v.push_back(static_cast<float>(c));
    return v;
  };
  const int spine_out = parts.add_float_accessor(quats({a, b}), "VEC4");
  const int arm_out = parts.add_float_accessor(quats({a, c, a}), "VEC4");
  parts.json["animations"] = {{{"name", "wave"},
                               {"samplers", {{{"input", t2}, {"output", spine_out}}, {{"input", t3}, {"output", arm_out}, {"interpolation", "STEP"}}}},
                               {"channels", {{{"sampler", 0}, {"target", {{"node", parts.node("Spine")}, {"path", "rotation"}}}},
                                             {{"sampler", 1}, {"target", {{"node", parts.node("LeftArm")}, {"path", "rotation"}}}}}}}};
  parts.write_glb(dir + "/anim.glb");
  const Character ch = load_ok(dir + "/anim.glb");
  ASSERT_EQ(ch.animations.size(), 1u);
  const rig::KeyedMotion& k = ch.animations[0].keys;
  EXPECT_EQ(ch.animations[0].name, "wave");
  ASSERT_EQ(k.times, (std::vector<double>{0.0, 0.5, 1.0}));
  const int spine = ch.skeleton.find("Spine"), arm = ch.skeleton.find("LeftArm"), head = ch.skeleton.find("Head");
  EXPECT_LT(rig::rotation_angle_between(k.rotation[1][spine], a.slerp(0.5, b)), 1e-6);
  EXPECT_LT(rig::rotation_angle_between(k.rotation[1][arm], c), 1e-6);
  EXPECT_LT(rig::rotation_angle_between(k.rotation[2][spine], b), 1e-6);
  EXPECT_LT(rig::rotation_angle_between(k.rotation[1][head], Quat::Identity()), 1e-12);  // no channel: node rotation
}

TEST(ReadAnimations, CubicSplineChannelsUseTheirValuePoints) {
  const test::TempDir tmp("cubic");
  const std::string& dir = tmp.path;
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  const Quat a(Eigen::AngleAxisd(0.2, Vec3::UnitY())), b(Eigen::AngleAxisd(0.9, Vec3::UnitY()));
  std::vector<float> out;
  for (const Quat& q : {a, b}) {
    for (int k = 0; k < 4; ++k) out.push_back(0.5f);  // in-tangent: must be ignored
    for (const double c : {q.x(), q.y(), q.z(), q.w()}) out.push_back(static_cast<float>(c));
    for (int k = 0; k < 4; ++k) out.push_back(-0.5f);  // out-tangent
  }
  const int t = parts.add_float_accessor({0.f, 2.f}, "SCALAR", true);
  const int r = parts.add_float_accessor(out, "VEC4");
  parts.json["animations"] = {{{"samplers", {{{"input", t}, {"output", r}, {"interpolation", "CUBICSPLINE"}}}},
                               {"channels", {{{"sampler", 0}, {"target", {{"node", parts.node("Neck")}, {"path", "rotation"}}}}}}}};
  parts.write_glb(dir + "/cubic.glb");
  const Character c = load_ok(dir + "/cubic.glb");
  ASSERT_EQ(c.animations.size(), 1u);
  EXPECT_EQ(c.animations[0].name, "animation 0");
  const rig::KeyedMotion& k = c.animations[0].keys;
  ASSERT_EQ(k.times.size(), 2u);
  const int neck = c.skeleton.find("Neck");
  EXPECT_LT(rig::rotation_angle_between(k.rotation[0][neck], a), 1e-6);
  EXPECT_LT(rig::rotation_angle_between(k.rotation[1][neck], b), 1e-6);
  bool noted = false;
  for (const std::string& n : c.notes) noted = noted || n.find("CUBICSPLINE") != std::string::npos;
  EXPECT_TRUE(noted);
}

}  // namespace
}  // namespace untangle::io

// Viewport picking (ui/picking.h): the ray through a pixel, and the joint a click selects.
#include "ui/picking.h"

#include <gtest/gtest.h>

#include "support/test_rig.h"

namespace untangle::ui {
namespace {

constexpr double kDot = 0.03;  // metres: the joint dots' pick radius

Ray along_z(double x, double y) {
  Ray ray;
  ray.origin = Vec3(x, y, -5.0);
  ray.direction = Vec3::UnitZ();
  return ray;
}

TEST(Picking, TheCentrePixelLooksAtTheCameraTarget) {
  render::OrbitCamera camera;
  camera.target = Vec3(0.2, 1.0, -0.3);
  camera.yaw = 0.7;
  camera.pitch = 0.3;
  const Ray ray = camera_ray(camera, 800, 600, Eigen::Vector2d(400.0, 300.0));
  const Vec3 to_target = (camera.target - ray.origin).normalized();
  EXPECT_GT(ray.direction.dot(to_target), 1.0 - 1e-9);
}

TEST(Picking, ACapsuleIsHitOnItsSideAndItsCapsAndMissedBeside) {
  const Vec3 a(0.0, 0.0, 0.0), b(1.0, 0.0, 0.0);
  EXPECT_NEAR(ray_capsule(along_z(0.5, 0.0), a, b, 0.1), 4.9, 1e-9);
  EXPECT_NEAR(ray_capsule(along_z(1.05, 0.0), a, b, 0.1), 5.0 - std::sqrt(0.01 - 0.0025), 1e-9);
  EXPECT_LT(ray_capsule(along_z(0.5, 0.2), a, b, 0.1), 0.0);
  EXPECT_LT(ray_capsule(along_z(1.2, 0.0), a, b, 0.1), 0.0);
}

// A Mixamo hand has finger roots a few centimetres from it, so their dots overlap the hand's; a click
// on the hand's dot picks the hand even where a finger's dot lies in front of it.
TEST(Picking, AClickOnOverlappingDotsPicksTheDotItIsNearest) {
  rig::JointFrames frames;
  frames.position = {Vec3(0.0, 0.0, 0.0), Vec3(0.025, 0.0, -0.04)};  // the hand, a finger root nearer the camera
  const rig::Body no_capsules;
  EXPECT_EQ(pick_joint(along_z(0.0, 0.0), no_capsules, frames, kDot), 0);
  EXPECT_EQ(pick_joint(along_z(0.025, 0.0), no_capsules, frames, kDot), 1);
  EXPECT_EQ(pick_joint(along_z(0.2, 0.0), no_capsules, frames, kDot), -1);
}

TEST(Picking, ACapsuleHitPicksTheNearerOfItsJoints) {
  const rig::Skeleton skeleton = testing::make_humanoid();
  const rig::Body body = rig::build_body(skeleton);
  rig::JointFrames frames;
  rig::forward_kinematics(skeleton, rig::rest_pose(skeleton), frames);
  const int arm = skeleton.find("LeftArm"), forearm = skeleton.find("LeftForeArm");
  for (const double u : {0.25, 0.75}) {
    const Vec3 at = (1.0 - u) * frames.position[arm] + u * frames.position[forearm];
    Ray ray;
    ray.origin = at + Vec3(0.0, 0.0, 3.0);
    ray.direction = -Vec3::UnitZ();
    EXPECT_EQ(pick_joint(ray, body, frames, 1e-4), u < 0.5 ? arm : forearm) << "at " << u << " of the upper arm";
  }
}

}  // namespace
}  // namespace untangle::ui

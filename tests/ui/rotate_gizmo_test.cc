// The rotate gizmo without a window: ring geometry, picking a ring with the mouse, the angle a drag
// along a ring turns; then dragging a ring through the editor turns only that coordinate, stops
// at the joint's limit, and (collision-aware) never makes the pose intersect.
#include "ui/rotate_gizmo.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rig/forward_kinematics.h"
#include "ui/editor.h"

namespace untangle::ui {
namespace {

constexpr int kWidth = 960, kHeight = 640;
const char* kPose = UNTANGLE_SOURCE_DIR "/assets/poses/legs_crossed.glb";

render::OrbitCamera oblique_camera(const Vec3& target) {
  render::OrbitCamera camera;
  camera.target = target;
  // Equally far from every axis: the three rings are equally open ellipses.
  camera.yaw = 45.0 * kDegToRad;
  camera.pitch = 35.26 * kDegToRad;
  camera.distance = 3.0;
  return camera;
}

// A camera looking straight down `axis` at `target` (the ring of that axis is a circle on screen).
render::OrbitCamera camera_along(const Vec3& target, const Vec3& axis) {
  render::OrbitCamera camera;
  camera.target = target;
  const Vec3 n = axis.normalized();
  camera.pitch = std::asin(std::clamp(n.y(), -0.98, 0.98));
  camera.yaw = std::atan2(n.x(), n.z());
  camera.distance = 3.0;
  return camera;
}

TEST(RotateGizmoTest, RingsLieAroundTheJointPerpendicularToTheirAxes) {
  RotateGizmo gizmo;
  const Vec3 center(0.1, 1.2, -0.05);
  const Mat3 axes = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  gizmo.place(center, axes, oblique_camera(center), kWidth, kHeight);
  EXPECT_GT(gizmo.radius(), 0.0);
  for (int a = 0; a < 3; ++a) {
    for (const Vec3& p : gizmo.ring_points(a, 36)) {
      EXPECT_NEAR((p - center).norm(), gizmo.radius(), 1e-9);
      EXPECT_NEAR((p - center).dot(axes.col(a)), 0.0, 1e-9);
    }
  }
  // A ring seen face on spans its pixel radius on screen whatever the zoom.
  for (double distance : {1.0, 6.0}) {
    render::OrbitCamera camera = camera_along(center, axes.col(2));
    camera.distance = distance;
    gizmo.place(center, axes, camera, kWidth, kHeight);
    const Eigen::Vector2d c = gizmo.to_pixel(center);
    for (const Vec3& p : gizmo.ring_points(2, 12)) {
      EXPECT_NEAR((gizmo.to_pixel(p) - c).norm(), RotateGizmo::kRadiusPixels, 0.05 * RotateGizmo::kRadiusPixels);
    }
  }
}

TEST(RotateGizmoTest, PickFindsTheRingUnderTheMouseAndNothingAwayFromThem) {
  RotateGizmo gizmo;
  const Vec3 center(0, 1, 0);
  gizmo.place(center, Mat3::Identity(), oblique_camera(center), kWidth, kHeight);
  for (int a = 0; a < 3; ++a) {
    // A front point of ring a that is clear of the other two rings on screen.
    int found = 0;
    for (const Vec3& p : gizmo.ring_points(a, 72)) {
      if (!gizmo.faces_camera(p)) continue;
      const Eigen::Vector2d px = gizmo.to_pixel(p);
      bool clear = true;
      for (int b = 0; b < 3; ++b)
        for (const Vec3& q : gizmo.ring_points(b, 360))
          if (b != a && (gizmo.to_pixel(q) - px).norm() < 2.0 * RotateGizmo::kPickPixels) clear = false;
      if (!clear) continue;
      EXPECT_EQ(gizmo.pick(px), a);
      EXPECT_EQ(gizmo.pick(px + Eigen::Vector2d(2, -2)), a) << "a few pixels off still picks it";
      ++found;
    }
    EXPECT_GE(found, 4) << "ring " << a;
  }
  const Eigen::Vector2d c = gizmo.to_pixel(center);
  EXPECT_EQ(gizmo.pick(c + Eigen::Vector2d(3.0 * RotateGizmo::kRadiusPixels, 0)), -1);
  // A locked coordinate's ring is not there to pick.
  gizmo.place(center, Mat3::Identity(), oblique_camera(center), kWidth, kHeight, {true, false, true});
  for (const Vec3& p : gizmo.ring_points(1, 72)) EXPECT_NE(gizmo.pick(gizmo.to_pixel(p)), 1);
}

TEST(RotateGizmoTest, DraggingAlongARingTurnsByTheAngleTravelled) {
  RotateGizmo gizmo;
  const Vec3 center(0, 1, 0);
  const Mat3 axes = Eigen::AngleAxisd(0.7, Vec3(0.3, 1, -0.2).normalized()).toRotationMatrix();
  for (int a = 0; a < 3; ++a) {
    gizmo.place(center, axes, camera_along(center, axes.col(a)), kWidth, kHeight);
    const std::vector<Vec3> ring = gizmo.ring_points(a, 72);  // 5 degrees apart, positive about the axis
    gizmo.begin(a, gizmo.to_pixel(ring[0]));
    double sum = 0.0;
    for (int i = 1; i <= 18; ++i) sum += gizmo.drag(gizmo.to_pixel(ring[i]));
    EXPECT_NEAR(sum, 90.0 * kDegToRad, 1e-3) << "ring " << a;
    EXPECT_NEAR(gizmo.total_angle(), sum, 1e-12);
    for (int i = 17; i >= 6; --i) sum += gizmo.drag(gizmo.to_pixel(ring[i]));
    EXPECT_NEAR(sum, 30.0 * kDegToRad, 1e-3) << "dragging back turns back";
    // The grab point follows the mouse around the ring.
    EXPECT_LT((gizmo.grab_point() - ring[6]).norm(), 1e-3);
    gizmo.end();
    EXPECT_EQ(gizmo.active(), -1);
  }
  // Seen edge-on, motion along the ring's screen tangent still turns it, with the right sign.
  const render::OrbitCamera side = camera_along(center, (axes.col(1) + 0.05 * axes.col(0)).normalized());  // ring 0 nearly edge-on
  gizmo.place(center, axes, side, kWidth, kHeight);
  const std::vector<Vec3> ring = gizmo.ring_points(0, 72);
  int front = -1;
  for (int i = 0; i < 72 && front < 0; ++i)
    if (gizmo.faces_camera(ring[i]) && gizmo.faces_camera(ring[(i + 2) % 72])) front = i;
  ASSERT_GE(front, 0);
  gizmo.begin(0, gizmo.to_pixel(ring[front]));
  const double turn = gizmo.drag(gizmo.to_pixel(ring[(front + 2) % 72]));
  EXPECT_GT(turn, 0.0);
}

class GizmoEditorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Status s = editor_.open(kPose);
    ASSERT_TRUE(s.is_ok()) << s.message();
  }
  const rig::Skeleton& skeleton() const { return editor_.character().skeleton; }
  double clearance(const VecX& q) const {
    double c = 0.0;
    editor_.energy_of(q, &c);
    return c;
  }
  // Drags ring `a` of the selected joint as the viewport does: the mouse goes around the ring
  // `steps` times 5 degrees (sign: direction), each frame asking the editor for the angle the
  // gizmo measured (the target clamped to the limits). Returns the smallest clearance seen.
  double drag_ring(int a, int steps, int direction, bool pass_through, bool* blocked = nullptr) {
    const int j = editor_.selected();
    const int k = 3 * j + a;
    rig::JointFrames frames;
    rig::forward_kinematics(skeleton(), editor_.pose(), frames);
    RotateGizmo gizmo;
    gizmo.place(frames.position[j], frames.axes[j], camera_along(frames.position[j], frames.axes[j].col(a)), kWidth,
                kHeight);
    const std::vector<Vec3> ring = gizmo.ring_points(a, 72);
    // Grab the ring where no other ring crosses it on screen.
    int first = 0;
    while (first < 72 && gizmo.pick(gizmo.to_pixel(ring[first])) != a) ++first;
    EXPECT_LT(first, 72) << "ring " << a << " cannot be picked";
    first %= 72;
    gizmo.begin(a, gizmo.to_pixel(ring[first]));
    editor_.begin_drag();
    double target = editor_.pose()[k], lowest = clearance(editor_.pose());
    for (int i = 1; i <= steps; ++i) {
      target = std::clamp(target + gizmo.drag(gizmo.to_pixel(ring[((first + direction * i) % 72 + 72) % 72])),
                          skeleton().lower(k), skeleton().upper(k));
      const runtime::DragResult r = editor_.turn_selected(a, target - editor_.pose()[k], pass_through);
      if (blocked && r.blocked) *blocked = true;
      lowest = std::min(lowest, clearance(editor_.pose()));
    }
    editor_.end_drag();
    gizmo.end();
    return lowest;
  }

  Editor editor_;
};

TEST_F(GizmoEditorTest, DraggingARingTurnsOnlyThatCoordinateAndIsOneUndoEntry) {
  const int arm = skeleton().find("LeftArm");
  ASSERT_GT(arm, 0);
  editor_.select(arm);
  const VecX start = editor_.pose();
  // The first free coordinate that can turn a little either way.
  for (int a = 0; a < 3; ++a) {
    const int k = 3 * arm + a;
    if (!skeleton().is_free(k)) continue;
    const int direction = start[k] + 0.2 < skeleton().upper(k) ? 1 : -1;
    drag_ring(a, 3, direction, true);  // 15 degrees, pass-through: nothing may cut it short
    const VecX delta = editor_.pose() - start;
    EXPECT_NEAR(delta[k], direction * 15.0 * kDegToRad, 1e-3) << "coordinate " << a;
    VecX others = delta;
    others[k] = 0.0;
    EXPECT_EQ(others.norm(), 0.0) << "a ring turns its own coordinate only";
    editor_.undo();
    EXPECT_TRUE(editor_.pose().isApprox(start)) << "one undo entry per drag";
    EXPECT_FALSE(editor_.can_undo());
    return;
  }
  FAIL() << "LeftArm has no free coordinate";
}

TEST_F(GizmoEditorTest, ATurnStopsAtTheJointLimit) {
  const int arm = skeleton().find("LeftArm");
  editor_.select(arm);
  for (int a = 0; a < 3; ++a) {
    const int k = 3 * arm + a;
    if (!skeleton().is_free(k) || !std::isfinite(skeleton().upper(k))) continue;
    // Far past the limit: 2.5 turns of the mouse around the ring.
    drag_ring(a, 180, 1, true);
    EXPECT_DOUBLE_EQ(editor_.pose()[k], skeleton().upper(k)) << "coordinate " << a;
    drag_ring(a, 180, -1, true);
    EXPECT_DOUBLE_EQ(editor_.pose()[k], skeleton().lower(k)) << "coordinate " << a;
    return;
  }
  FAIL() << "LeftArm has no limited coordinate";
}

TEST_F(GizmoEditorTest, CollisionAwareTurnsNeverIntersectPassThroughDoes) {
  // Find a ring drag that passes a limb through another when collisions are ignored: in this
  // tangled pose (legs crossed) the legs and arms have many.
  const VecX start = editor_.pose();
  ASSERT_GT(clearance(start), 0.0);
  for (const char* name : {"LeftUpLeg", "RightUpLeg", "LeftLeg", "LeftArm", "RightArm", "LeftForeArm"}) {
    const int j = skeleton().find(name);
    if (j <= 0) continue;
    editor_.select(j);
    for (int a = 0; a < 3; ++a) {
      if (!skeleton().is_free(3 * j + a)) continue;
      for (int direction : {1, -1}) {
        editor_.set_pose(start);
        if (drag_ring(a, 30, direction, true) > 0.0) continue;  // 150 degrees without touching
        // This drag does pass through: collision-aware, the same drag must stop short.
        editor_.set_pose(start);
        bool blocked = false;
        const double lowest = drag_ring(a, 30, direction, false, &blocked);
        EXPECT_GT(lowest, 0.0) << name << " coordinate " << a;
        EXPECT_TRUE(blocked);
        VecX others = editor_.pose() - start;
        others[3 * j + a] = 0.0;
        EXPECT_EQ(others.norm(), 0.0);
        return;
      }
    }
  }
  FAIL() << "no ring drag of this pose passes a limb through another";
}

}  // namespace
}  // namespace untangle::ui

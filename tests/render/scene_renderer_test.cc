// Renders the benchmark rig headless (OSMesa) and checks properties of the picture rather than
// comparing against a stored image, so the test survives shading tweaks but not real breakage.
#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "io/character.h"
#include "render/gl_api.h"
#include "render/osmesa_context.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"

namespace untangle::render {
namespace {

constexpr int kSize = 256;

class SceneRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto context = OsmesaContext::create(kSize, kSize);
    if (!context.is_ok()) GTEST_SKIP() << "No OSMesa context: " << context.status().message();
    context_ = std::move(*context);
    Status loaded = load_gl_api(&OsmesaContext::get_proc, gl_);
    ASSERT_TRUE(loaded.is_ok()) << loaded.message();
    auto renderer = SceneRenderer::create(gl_);
    ASSERT_TRUE(renderer.is_ok()) << renderer.status().message();
    renderer_ = std::move(*renderer);

    auto character = io::load_character(UNTANGLE_BENCH_DIR "/rig.glb");
    ASSERT_TRUE(character.is_ok()) << character.status().message();
    character_ = std::move(*character);
    body_ = rig::build_body(character_.skeleton);
    ASSERT_FALSE(body_.segments.empty());

    // Fixed camera: framed once on the file's pose, from the front (yaw 0 looks at a glTF
    // character's face, its left side on the image's right), slightly from above.
    rig::JointFrames frames;
    rig::forward_kinematics(character_.skeleton, character_.pose, frames);
    camera_ = frame_body(body_, frames, 0.0, 10.0 * kDegToRad);
    style_.floor_height = lowest_point(body_, frames);
  }

  void TearDown() override {
    renderer_.reset();  // its GL objects go while the context still exists
    context_.reset();
  }

  std::vector<std::uint8_t> render(const VecX& q) {
    rig::JointFrames frames;
    rig::forward_kinematics(character_.skeleton, q, frames);
    Status drawn = renderer_->draw(body_, frames, camera_, style_, kSize, kSize);
    EXPECT_TRUE(drawn.is_ok()) << drawn.message();
    return context_->read_rgba();
  }

  static const std::uint8_t* pixel(const std::vector<std::uint8_t>& image, int x, int y) {
    return &image[(static_cast<std::size_t>(y) * kSize + x) * 4];
  }

  bool is_background(const std::vector<std::uint8_t>& image, int x, int y) const {
    const std::uint8_t* p = pixel(image, x, y);
    return p[0] == style_.background[0] && p[1] == style_.background[1] && p[2] == style_.background[2];
  }

  std::unique_ptr<OsmesaContext> context_;
  GlApi gl_;
  std::unique_ptr<SceneRenderer> renderer_;
  io::Character character_;
  rig::Body body_;
  OrbitCamera camera_;
  SceneStyle style_;
};

TEST_F(SceneRendererTest, CornerIsClearColourAndCentreIsBody) {
  const std::vector<std::uint8_t> image = render(character_.pose);
  ASSERT_EQ(image.size(), static_cast<std::size_t>(kSize) * kSize * 4);
  // Top corners look above the horizon (the camera pitches down only 10 degrees): pure clear colour.
  EXPECT_TRUE(is_background(image, 0, 0));
  EXPECT_TRUE(is_background(image, kSize - 1, 0));
  EXPECT_EQ(pixel(image, 0, 0)[3], 255);
  // The camera looks at the body's bounding-box centre, on the trunk.
  EXPECT_FALSE(is_background(image, kSize / 2, kSize / 2));
  // Top-down read-back: the head is in the upper half, the feet (over the floor) in the lower.
  const Eigen::Vector2d head = project_to_pixel(camera_, kSize, kSize,
                                                rig::joint_positions(character_.skeleton, character_.pose)
                                                    [character_.skeleton.find("Head")]);
  EXPECT_LT(head.y(), kSize / 2);
}

TEST_F(SceneRendererTest, TheBodyShowsThroughTheFloorFromBelow) {
  // Look up from under the floor: the pixels the body covers from there differ from the floor-only
  // picture of the same camera (the floor must not hide the body).
  camera_.pitch = -30.0 * kDegToRad;
  ASSERT_LT(camera_.eye().y(), style_.floor_height);
  const std::vector<std::uint8_t> with_body = render(character_.pose);
  rig::Body empty;
  rig::JointFrames frames;
  rig::forward_kinematics(character_.skeleton, character_.pose, frames);
  ASSERT_TRUE(renderer_->draw(empty, frames, camera_, style_, kSize, kSize).is_ok());
  const std::vector<std::uint8_t> floor_only = context_->read_rgba();
  const Eigen::Vector2d hips = project_to_pixel(camera_, kSize, kSize, frames.position[0]);
  ASSERT_GE(hips.x(), 0);
  ASSERT_LT(hips.x(), kSize);
  ASSERT_GE(hips.y(), 0);
  ASSERT_LT(hips.y(), kSize);
  const std::uint8_t* a = pixel(with_body, int(hips.x()), int(hips.y()));
  const std::uint8_t* b = pixel(floor_only, int(hips.x()), int(hips.y()));
  EXPECT_TRUE(a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) << "the hips are hidden by the floor";
}

TEST_F(SceneRendererTest, RenderIsDeterministic) {
  const std::vector<std::uint8_t> first = render(character_.pose);
  const std::vector<std::uint8_t> second = render(character_.pose);
  EXPECT_TRUE(first == second);
}

TEST_F(SceneRendererTest, MovingTheLeftArmChangesOnlyTheRightHalf) {
  const rig::Skeleton& skeleton = character_.skeleton;
  const int arm = skeleton.find("LeftArm");
  ASSERT_GE(arm, 0);
  VecX moved = character_.pose;
  moved(3 * arm + 2) += 0.7;  // swing the upper arm (its z coordinate) by 40 degrees

  // Preconditions from geometry alone: the arm really moves, and every joint it carries stays
  // well inside the image's right half (the character's left faces the camera's right).
  const std::vector<Vec3> before = rig::joint_positions(skeleton, character_.pose);
  const std::vector<Vec3> after = rig::joint_positions(skeleton, moved);
  const int hand = skeleton.find("LeftHand");
  ASSERT_GE(hand, 0);
  ASSERT_GT((after[hand] - before[hand]).norm(), 0.1);
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    if (!skeleton.is_ancestor_or_self(arm, j)) continue;
    for (const Vec3& p : {before[j], after[j]}) {
      ASSERT_GT(project_to_pixel(camera_, kSize, kSize, p).x(), kSize / 2 + 16) << skeleton.joint(j).name;
    }
  }

  const std::vector<std::uint8_t> a = render(character_.pose);
  const std::vector<std::uint8_t> b = render(moved);
  int changed_left = 0, changed_right = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const std::uint8_t* pa = pixel(a, x, y);
      const std::uint8_t* pb = pixel(b, x, y);
      if (pa[0] == pb[0] && pa[1] == pb[1] && pa[2] == pb[2]) continue;
      (x < kSize / 2 ? changed_left : changed_right) += 1;
    }
  }
  RecordProperty("changed_left", changed_left);
  RecordProperty("changed_right", changed_right);
  EXPECT_EQ(changed_left, 0);
  EXPECT_GT(changed_right, 100);
}

TEST(GlApiTest, MissingEntryPointsAreNamed) {
  GlApi gl;
  Status status = load_gl_api([](const char*) -> void* { return nullptr; }, gl);
  ASSERT_FALSE(status.is_ok());
  EXPECT_NE(status.message().find("glDrawElements"), std::string::npos);
}

}  // namespace
}  // namespace untangle::render

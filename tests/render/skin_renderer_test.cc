// The default character and the benchmark rig skinned on the GPU, headless, at a fixed camera,
// against golden images.
// Tolerance: a pixel matches when every channel differs by at most 8; at least 99.5% must match
// (llvmpipe versions may differ in rasterisation at edges, not in what is drawn).
// Regenerate after an intended change: UNTANGLE_UPDATE_GOLDEN=1 ./build/tests/render_skin_tests
#include "render/skin_renderer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "io/character.h"
#include "render/osmesa_context.h"
#include "render/overlay_renderer.h"
#include "render/png_read.h"
#include "render/png_write.h"
#include "rig/body.h"

namespace untangle::render {
namespace {

constexpr int kWidth = 320, kHeight = 320;

TEST(SkinRendererTest, SkinningMatricesAreIdentityAtTheBindPose) {
  auto character = io::load_character(UNTANGLE_BENCH_DIR "/rig.glb");
  ASSERT_TRUE(character.is_ok()) << character.status().message();
  rig::JointFrames bind;
  rig::forward_kinematics(character->skeleton, rig::rest_pose(character->skeleton), bind);
  for (const Eigen::Matrix4f& m : skinning_matrices(bind, bind)) EXPECT_TRUE(m.isIdentity(1e-5f));
}

void expect_matches_golden(const std::string& pose_file, const std::string& golden_file) {
  auto context = OsmesaContext::create(kWidth, kHeight);
  if (!context.is_ok()) GTEST_SKIP() << "No OSMesa context: " << context.status().message();
  GlApi gl;
  ASSERT_TRUE(load_gl_api(&OsmesaContext::get_proc, gl).is_ok());
  auto character = io::load_character(pose_file);
  ASSERT_TRUE(character.is_ok()) << character.status().message();
  ASSERT_FALSE(character->skin.empty());
  const rig::Body body = rig::build_body(character->skeleton);
  rig::JointFrames bind, posed;
  rig::forward_kinematics(character->skeleton, rig::rest_pose(character->skeleton), bind);
  rig::forward_kinematics(character->skeleton, character->pose, posed);
  {
    auto scene = SceneRenderer::create(gl);
    auto skin = SkinRenderer::create(gl);
    ASSERT_TRUE(scene.is_ok()) << scene.status().message();
    ASSERT_TRUE(skin.is_ok()) << skin.status().message();
    ASSERT_TRUE((*skin)->upload(character->skin, character->skeleton.joint_count()).is_ok());
    OrbitCamera camera = frame_body(body, posed, 25.0 * kDegToRad, 10.0 * kDegToRad);
    SceneStyle style;
    style.floor_height = lowest_point(body, bind);
    (*scene)->begin_frame(camera, style, kWidth, kHeight);
    (*skin)->draw(skinning_matrices(bind, posed), camera, style, kWidth, kHeight, Vec3(0.8, 0.7, 0.62), 1.0);
  }
  const std::vector<std::uint8_t> frame = (*context)->read_rgba();
  if (std::getenv("UNTANGLE_UPDATE_GOLDEN") != nullptr) {
    ASSERT_TRUE(png_write(golden_file.c_str(), kWidth, kHeight, frame).is_ok());
    GTEST_SKIP() << "wrote " << golden_file;
  }
  auto golden = png_read(golden_file);
  ASSERT_TRUE(golden.is_ok()) << golden.status().message();
  ASSERT_EQ(golden->width, kWidth);
  ASSERT_EQ(golden->height, kHeight);
  int matching = 0, skin_pixels = 0;
  for (int i = 0; i < kWidth * kHeight; ++i) {
    bool same = true;
    for (int c = 0; c < 3; ++c) same &= std::abs(int(frame[4 * i + c]) - int(golden->rgba[4 * i + c])) <= 8;
    matching += same;
    // Warm pixels: the skinned body (the floor and background are blue-grey).
    skin_pixels += frame[4 * i] > frame[4 * i + 2] + 12;
  }
  EXPECT_GE(matching, int(0.995 * kWidth * kHeight)) << "of " << kWidth * kHeight << " pixels";
  EXPECT_GT(skin_pixels, kWidth * kHeight / 50) << "the body must be drawn";
}

TEST(SkinRendererTest, DefaultCharacterMatchesItsGoldenImage) {
  expect_matches_golden(UNTANGLE_SOURCE_DIR "/assets/poses/eagle.glb",
                        UNTANGLE_SOURCE_DIR "/tests/golden/default_character_eagle.png");
}

TEST(SkinRendererTest, BenchRigMatchesItsGoldenImage) {
  expect_matches_golden(UNTANGLE_BENCH_DIR "/unfold/pose_000.glb", UNTANGLE_SOURCE_DIR "/tests/golden/bench_rig_skinned.png");
}

}  // namespace
}  // namespace untangle::render

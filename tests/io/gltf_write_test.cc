// save_pose and save_motion: round trips through the loader, what the written file holds, and
// that failures write nothing (animations the file has, and repaired clips: animation_write_test.cc).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "glb_edit.h"
#include "gltf_write_fixture.h"
#include "io/character.h"
#include "rig/euler.h"
#include "rig/forward_kinematics.h"

namespace untangle::io {
namespace {

using test::bench;
using test::GltfParts;
using test::GltfWrite;
using test::load_ok;

TEST_F(GltfWrite, SavePoseRoundTripsBothFormats) {
  for (const char* name : {"/pose.glb", "/pose.gltf"}) {
    const std::string path = dir_ + name;
    const Status s = save_pose(rig_, pose_, path);
    ASSERT_TRUE(s.is_ok()) << s.message();
    const Character back = load_ok(path);
    ASSERT_EQ(back.skeleton.joint_count(), 22);
    EXPECT_LT((back.pose - pose_).cwiseAbs().maxCoeff(), 1e-9) << name;
    EXPECT_EQ(back.joint_nodes, rig_.joint_nodes);
    for (int j = 0; j < 22; ++j) {
      const rig::Joint& a = rig_.skeleton.joint(j);
      const rig::Joint& b = back.skeleton.joint(j);
      EXPECT_EQ(a.name, b.name);
      EXPECT_EQ(a.radius, b.radius) << a.name;
      EXPECT_EQ(a.has_limits, b.has_limits);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.limits[k].lo, b.limits[k].lo, 1e-15);
      EXPECT_TRUE(a.offset.isApprox(b.offset, 1e-12) || a.offset.norm() < 1e-15);
    }
    EXPECT_EQ(back.skin.positions.size(), rig_.skin.positions.size());
    EXPECT_TRUE(back.skin.positions[123].isApprox(rig_.skin.positions[123], 1e-12));
    EXPECT_TRUE(back.animations.empty());
  }
  // Writing the rest pose gives the rig again.
  ASSERT_TRUE(save_pose(rig_, rig_.pose, dir_ + "/rest.glb").is_ok());
  EXPECT_LT(load_ok(dir_ + "/rest.glb").pose.cwiseAbs().maxCoeff(), 1e-12);
}

TEST_F(GltfWrite, GlbHoldsOneBufferAndKeepsNodeExtras) {
  ASSERT_TRUE(save_pose(rig_, pose_, dir_ + "/pose.glb").is_ok());
  const GltfParts out = GltfParts::read_glb(dir_ + "/pose.glb");
  ASSERT_EQ(out.json["buffers"].size(), 1u);
  EXPECT_FALSE(out.json["buffers"][0].contains("uri"));
  for (const auto& v : out.json["bufferViews"]) EXPECT_EQ(v.value("byteOffset", 0) % 4, 0);
  const auto& spine = out.json["nodes"][out.node("Spine")];
  EXPECT_DOUBLE_EQ(spine["extras"]["radius"].get<double>(), 0.11);
  EXPECT_EQ(spine["extras"]["limits_deg"][0][1].get<double>(), 60.0);
  EXPECT_FALSE(spine.contains("matrix"));
  EXPECT_EQ(out.json["accessors"][0]["min"].size(), 3u);
}

TEST_F(GltfWrite, PositionBoundsAreRecomputedWhenMissing) {
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  const auto want_min = parts.json["accessors"][0]["min"], want_max = parts.json["accessors"][0]["max"];
  parts.json["accessors"][0].erase("min");
  parts.json["accessors"][0].erase("max");
  parts.write_glb(dir_ + "/no_bounds.glb");
  ASSERT_TRUE(save_pose(load_ok(dir_ + "/no_bounds.glb"), pose_, dir_ + "/bounds.glb").is_ok());
  const GltfParts out = GltfParts::read_glb(dir_ + "/bounds.glb");
  EXPECT_EQ(out.json["accessors"][0]["min"], want_min);
  EXPECT_EQ(out.json["accessors"][0]["max"], want_max);
}

TEST_F(GltfWrite, FittedRadiiAreWrittenAsExtras) {
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  auto& arm = parts.json["nodes"][parts.node("LeftForeArm")];
  arm["extras"].erase("radius");
  arm["extras"]["note"] = "keep me";
  parts.write_glb(dir_ + "/no_radius.glb");
  const Character c = load_ok(dir_ + "/no_radius.glb");
  const int j = c.skeleton.find("LeftForeArm");
  ASSERT_TRUE(c.radius_fitted[j]);
  ASSERT_TRUE(save_pose(c, c.pose, dir_ + "/fitted.glb").is_ok());
  const Character back = load_ok(dir_ + "/fitted.glb");
  EXPECT_FALSE(back.radius_fitted[j]);
  EXPECT_DOUBLE_EQ(back.skeleton.joint(j).radius, c.skeleton.joint(j).radius);
  const GltfParts out = GltfParts::read_glb(dir_ + "/fitted.glb");
  EXPECT_EQ(out.json["nodes"][out.node("LeftForeArm")]["extras"]["note"], "keep me");
  EXPECT_TRUE(back.skeleton.joint(j).has_limits);
}

TEST_F(GltfWrite, MatrixJointsAreWrittenAsTrs) {
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  auto& spine = parts.json["nodes"][parts.node("Spine")];
  spine.erase("rotation");
  spine.erase("translation");
  spine["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0.1, 0, 1};
  parts.write_glb(dir_ + "/matrix.glb");
  const Character c = load_ok(dir_ + "/matrix.glb");
  ASSERT_TRUE(save_pose(c, pose_, dir_ + "/trs.glb").is_ok());
  const GltfParts out = GltfParts::read_glb(dir_ + "/trs.glb");
  const auto& node = out.json["nodes"][out.node("Spine")];
  EXPECT_FALSE(node.contains("matrix"));
  ASSERT_TRUE(node.contains("rotation") && node.contains("translation"));
  EXPECT_NEAR(node["translation"][1].get<double>(), 0.1, 1e-12);
  EXPECT_LT((load_ok(dir_ + "/trs.glb").pose - pose_).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(GltfWrite, SaveMotionKeysReproduceTheFrames) {
  const rig::Motion m = motion(7, 24.0);
  for (const char* name : {"/motion.glb", "/motion.gltf"}) {
    const std::string path = dir_ + name;
    const Status s = save_motion(rig_, m, "untangled", path);
    ASSERT_TRUE(s.is_ok()) << s.message();
    const Character back = load_ok(path);
    EXPECT_LT((back.pose - m.frames[0]).cwiseAbs().maxCoeff(), 1e-9) << "nodes hold frame 0";
    ASSERT_EQ(back.animations.size(), 1u);
    EXPECT_EQ(back.animations[0].name, "untangled");
    const rig::KeyedMotion& keys = back.animations[0].keys;
    EXPECT_EQ(keys.interpolation, rig::KeyInterpolation::kLinear);
    ASSERT_EQ(keys.times.size(), m.frames.size());
    for (size_t k = 0; k < keys.times.size(); ++k) {
      EXPECT_NEAR(keys.times[k], k / 24.0, 1e-6);
      for (int j = 0; j < 22; ++j) {
        const Quat want = rig::local_rotation(rig_.skeleton.joint(j), m.frames[k].segment<3>(3 * j));
        EXPECT_LT(rig::rotation_angle_between(keys.rotation[k][j], want), 1e-5) << "frame " << k << " joint " << j;
      }
    }
  }
  // Stored quaternions are sign-continuous key to key.
  const GltfParts out = GltfParts::read_glb(dir_ + "/motion.glb");
  const auto& anim = out.json["animations"][0];
  EXPECT_EQ(anim["channels"].size(), 22u);
  const auto& time = out.json["accessors"][anim["samplers"][0]["input"].get<int>()];
  EXPECT_EQ(time["min"][0].get<double>(), 0.0);
  EXPECT_NEAR(time["max"][0].get<double>(), 6 / 24.0, 1e-6);
  for (const auto& sampler : anim["samplers"]) {
    const auto& acc = out.json["accessors"][sampler["output"].get<int>()];
    const auto& view = out.json["bufferViews"][acc["bufferView"].get<int>()];
    EXPECT_FALSE(view.contains("target"));
    const float* q = reinterpret_cast<const float*>(out.bin.data() + view.value("byteOffset", 0));
    for (int k = 1; k < 7; ++k) {
      double dot = 0.0, norm = 0.0;
      for (int c = 0; c < 4; ++c) {
        dot += q[4 * k + c] * q[4 * (k - 1) + c];
        norm += q[4 * k + c] * q[4 * k + c];
      }
      EXPECT_GE(dot, 0.0);
      EXPECT_NEAR(norm, 1.0, 1e-6);
    }
  }
}

TEST_F(GltfWrite, ImagesAreCarriedOverUndecoded) {
  // Not decodable as PNG past its signature: loading must not try to decode it.
  const std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 1, 2, 3, 4, 5, 6, 7};
  const std::vector<uint8_t> jpg = {0xFF, 0xD8, 0xFF, 9, 8, 7};
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  while (parts.bin.size() % 4) parts.bin.push_back(0);
  const size_t at = parts.bin.size();
  parts.bin.insert(parts.bin.end(), png.begin(), png.end());
  parts.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", at}, {"byteLength", png.size()}});
  const int view = static_cast<int>(parts.json["bufferViews"].size()) - 1;
  parts.json["images"] = {{{"bufferView", view}, {"mimeType", "image/png"}},
                          {{"uri", "data:image/jpeg;base64," + test::base64(jpg)}},
                          {{"uri", "skin%20tone.png"}}};
  test::write_bytes(dir_ + "/skin tone.png", png);
  parts.json["textures"] = {{{"source", 0}}, {{"source", 1}}, {{"source", 2}}};
  parts.json["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  parts.json["meshes"][0]["primitives"][0]["material"] = 0;
  parts.write_gltf_embedded(dir_ + "/textured.gltf");
  const Character c = load_ok(dir_ + "/textured.gltf");
  for (const char* name : {"/out.glb", "/out.gltf"}) {
    ASSERT_TRUE(save_pose(c, pose_, dir_ + name).is_ok());
    ASSERT_TRUE(load_character(dir_ + name).is_ok());
  }
  const GltfParts out = GltfParts::read_glb(dir_ + "/out.glb");
  const auto& images = out.json["images"];
  ASSERT_EQ(images.size(), 3u);
  auto bytes_of = [&](const nlohmann::json& image) {
    const auto& v = out.json["bufferViews"][image["bufferView"].get<int>()];
    const size_t offset = v.value("byteOffset", size_t(0));
    return std::vector<uint8_t>(out.bin.begin() + offset, out.bin.begin() + offset + v["byteLength"].get<size_t>());
  };
  EXPECT_EQ(images[0]["mimeType"], "image/png");
  EXPECT_EQ(bytes_of(images[0]), png);
  EXPECT_EQ(images[1]["mimeType"], "image/jpeg");  // the data URI's bytes, moved into the buffer
  EXPECT_EQ(bytes_of(images[1]), jpg);
  EXPECT_EQ(images[2]["uri"], "skin%20tone.png");  // external: written back as it was
  EXPECT_EQ(out.json["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"], 0);
}

TEST_F(GltfWrite, BadInputWritesNothing) {
  const std::string path = dir_ + "/existing.glb";
  test::write_bytes(path, {'o', 'l', 'd'});
  VecX nan_q = pose_;
  nan_q[10] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(save_pose(rig_, nan_q, path).code(), StatusCode::kInvalidInput);
  EXPECT_EQ(save_pose(rig_, VecX::Zero(5), path).code(), StatusCode::kInvalidInput);
  EXPECT_EQ(save_motion(rig_, rig::Motion{}, "empty", path).code(), StatusCode::kInvalidInput);
  rig::Motion bad = motion(4);
  bad.frames[2][7] = std::numeric_limits<double>::infinity();
  const Status s = save_motion(rig_, bad, "bad", path);
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
  EXPECT_NE(s.message().find("frame 2"), std::string::npos) << s.message();
  rig::Motion short_frame = motion(4);
  short_frame.frames[1] = VecX::Zero(3);
  EXPECT_EQ(save_motion(rig_, short_frame, "short", path).code(), StatusCode::kInvalidInput);
  rig::Motion no_rate = motion(4, 0.0);
  EXPECT_EQ(save_motion(rig_, no_rate, "rate", path).code(), StatusCode::kInvalidInput);
  // Keys made for another motion (a frame short, or a joint short) are a caller's bug, not written.
  const rig::Motion four = motion(4);
  rig::KeyedMotion keys = rig::keyed_from_motion(rig_.skeleton, motion(3));
  EXPECT_EQ(save_motion(rig_, four, keys, "keys", path).code(), StatusCode::kInternal);
  keys = rig::keyed_from_motion(rig_.skeleton, four);
  keys.rotation[1].pop_back();
  EXPECT_EQ(save_motion(rig_, four, keys, "keys", path).code(), StatusCode::kInternal);
  EXPECT_EQ(save_pose(rig_, pose_, dir_ + "/pose.obj").code(), StatusCode::kInvalidInput);
  EXPECT_EQ(save_pose(Character{}, pose_, path).code(), StatusCode::kInvalidInput);
  EXPECT_EQ(test::read_text(path), "old");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), std::filesystem::directory_iterator()), 1);
  // Writing where no directory exists fails as an io error and leaves nothing behind.
  EXPECT_EQ(save_pose(rig_, pose_, dir_ + "/missing/dir/pose.glb").code(), StatusCode::kIoError);
  // A good write replaces the old file.
  ASSERT_TRUE(save_pose(rig_, pose_, path).is_ok());
  EXPECT_TRUE(load_character(path).is_ok());
}

}  // namespace
}  // namespace untangle::io

// save_pose and save_motion: round trips through the loader, what the written file holds, and
// that failures write nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "glb_edit.h"
#include "io/character.h"
#include "rig/euler.h"
#include "rig/forward_kinematics.h"

namespace untangle::io {
namespace {

using test::bench;
using test::GltfParts;

using test::load_ok;

class GltfWrite : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::make_temp_dir("write");
    rig_ = load_ok(bench("rig.glb"));
    auto q = match_pose(rig_, load_ok(bench("unfold/pose_007.glb")));
    ASSERT_TRUE(q.is_ok());
    pose_ = *q;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Rest to pose_ in `frames` frames, linear in q.
  rig::Motion motion(int frames, double fps = 30.0) const {
    rig::Motion m;
    m.fps = fps;
    for (int k = 0; k < frames; ++k) m.frames.push_back(pose_ * (static_cast<double>(k) / (frames - 1)));
    return m;
  }

  std::string dir_;
  Character rig_;
  VecX pose_;
};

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

// The rotations as glTF stores them (x, y, z, w per key).
std::vector<float> gltf_keys(std::initializer_list<Quat> rotations) {
  std::vector<float> v;
  for (const Quat& q : rotations)
    for (const double c : {q.x(), q.y(), q.z(), q.w()}) v.push_back(static_cast<float>(c));
  return v;
}

// The bytes a float accessor reads (tightly packed views, as GltfParts and the writer make them).
std::vector<uint8_t> accessor_bytes(const GltfParts& p, int accessor) {
  const auto& a = p.json["accessors"][accessor];
  const auto& view = p.json["bufferViews"][a["bufferView"].get<int>()];
  const std::string type = a["type"];
  const size_t components = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 0;
  const size_t at = view.value("byteOffset", size_t{0}) + a.value("byteOffset", size_t{0});
  return {p.bin.begin() + at, p.bin.begin() + at + a["count"].get<size_t>() * components * sizeof(float)};
}

// A file with an animation of its own (made by another tool; here by hand, STEP keys on two
// joints) that is even called "unfold": writing a motion or a pose keeps it, keys, samplers and
// bytes as they were, beside the new animation, which takes the first free name.
TEST_F(GltfWrite, SavingKeepsTheFilesOwnAnimations) {
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  const Quat id = Quat::Identity(), r1(Eigen::AngleAxisd(0.4, Vec3::UnitZ())), r2(Eigen::AngleAxisd(-0.7, Vec3::UnitX()));
  const int arm_node = parts.node("LeftArm"), knee_node = parts.node("RightLeg");
  parts.add_rotation_animation("unfold", {0.0f, 0.5f, 1.25f},
                               {{arm_node, gltf_keys({id, r1, r2})}, {knee_node, gltf_keys({r2, id, r1})}}, "STEP");
  parts.write_glb(dir_ + "/own.glb");
  const Character own = load_ok(dir_ + "/own.glb");
  ASSERT_EQ(own.animations.size(), 1u);

  ASSERT_TRUE(save_motion(own, motion(5), "unfold", dir_ + "/a.glb").is_ok());
  const Character a = load_ok(dir_ + "/a.glb");
  ASSERT_EQ(a.animations.size(), 2u);
  EXPECT_EQ(a.animations[0].name, "unfold");
  EXPECT_EQ(a.animations[1].name, "unfold.1");
  EXPECT_EQ(a.animations[1].keys.times.size(), 5u) << "the new animation is the motion";
  // The original's keys: the same times, interpolation and rotations of the joints it animates
  // (the others hold their node rotation, which is now the motion's first frame, as glTF says).
  const rig::KeyedMotion& before = own.animations[0].keys;
  const rig::KeyedMotion& after = a.animations[0].keys;
  EXPECT_EQ(after.times, before.times);
  EXPECT_EQ(after.interpolation, rig::KeyInterpolation::kStep);
  ASSERT_EQ(after.rotation.size(), before.rotation.size());
  for (const char* name : {"LeftArm", "RightLeg"}) {
    const int j = a.skeleton.find(name);
    for (size_t k = 0; k < before.times.size(); ++k)
      EXPECT_EQ(after.rotation[k][j].coeffs(), before.rotation[k][j].coeffs()) << name << " key " << k;
  }
  // In the file: the kept samplers read the very bytes they read before.
  const GltfParts out = GltfParts::read_glb(dir_ + "/a.glb");
  ASSERT_EQ(out.json["animations"].size(), 2u);
  const auto& kept = out.json["animations"][0];
  const auto& made = parts.json["animations"][0];
  ASSERT_EQ(kept["samplers"].size(), made["samplers"].size());
  for (size_t i = 0; i < made["samplers"].size(); ++i) {
    EXPECT_EQ(kept["samplers"][i]["interpolation"], "STEP");
    for (const char* end : {"input", "output"})
      EXPECT_EQ(accessor_bytes(out, kept["samplers"][i][end].get<int>()), accessor_bytes(parts, made["samplers"][i][end].get<int>()))
          << "sampler " << i << " " << end;
  }
  EXPECT_EQ(kept["channels"], made["channels"]);

  // Written again under the same name: the next free suffix; a pose keeps all three.
  ASSERT_TRUE(save_motion(a, motion(3), "unfold", dir_ + "/b.glb").is_ok());
  const Character b = load_ok(dir_ + "/b.glb");
  ASSERT_EQ(b.animations.size(), 3u);
  EXPECT_EQ(b.animations[2].name, "unfold.2");
  ASSERT_TRUE(save_pose(b, pose_, dir_ + "/c.glb").is_ok());
  const Character c = load_ok(dir_ + "/c.glb");
  ASSERT_EQ(c.animations.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(c.animations[i].name, b.animations[i].name);
    EXPECT_EQ(c.animations[i].keys.times, b.animations[i].keys.times);
  }
  EXPECT_LT((c.pose - pose_).cwiseAbs().maxCoeff(), 1e-9) << "the nodes hold the saved pose";
}

// Fails the test for every accessor and buffer view of the file that nothing reads: primitives,
// morph targets, skins and samplers read accessors; accessors and images read views.
void expect_everything_read(const GltfParts& out) {
  std::vector<int> accessor_readers(out.json["accessors"].size(), 0), view_readers(out.json["bufferViews"].size(), 0);
  for (const auto& mesh : out.json["meshes"])
    for (const auto& prim : mesh["primitives"]) {
      for (const auto& [name, a] : prim["attributes"].items()) ++accessor_readers.at(a.get<int>());
      if (prim.contains("indices")) ++accessor_readers.at(prim["indices"].get<int>());
      for (const auto& target : prim.value("targets", nlohmann::json::array()))
        for (const auto& [name, a] : target.items()) ++accessor_readers.at(a.get<int>());
    }
  for (const auto& skin : out.json["skins"])
    if (skin.contains("inverseBindMatrices")) ++accessor_readers.at(skin["inverseBindMatrices"].get<int>());
  for (const auto& a : out.json["animations"])
    for (const auto& sampler : a["samplers"]) {
      ++accessor_readers.at(sampler["input"].get<int>());
      ++accessor_readers.at(sampler["output"].get<int>());
    }
  for (const auto& a : out.json["accessors"]) ++view_readers.at(a["bufferView"].get<int>());
  for (const auto& image : out.json.value("images", nlohmann::json::array()))
    if (image.contains("bufferView")) ++view_readers.at(image["bufferView"].get<int>());
  for (size_t a = 0; a < accessor_readers.size(); ++a) EXPECT_GT(accessor_readers[a], 0) << "accessor " << a;
  for (size_t v = 0; v < view_readers.size(); ++v) EXPECT_GT(view_readers[v], 0) << "buffer view " << v;
}

// Repaired clips (save_animations, here two at once, as `repair --all` writes them) replace their
// joints' rotation keys and keep what else they animate: here the root's translation, on the same
// key-time accessor as the first clip's rotations. The file then holds no accessor and no buffer
// view that nothing reads (the keys replaced are gone from it, not left behind as the validator's
// UNUSED_OBJECT), and the translation reads its old bytes.
TEST_F(GltfWrite, RepairedClipsKeepTheirOtherChannelsAndNothingTheyReplaced) {
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  const Quat id = Quat::Identity(), r1(Eigen::AngleAxisd(0.4, Vec3::UnitZ()));
  const int arm_node = parts.node("LeftArm"), hips_node = parts.node("Hips");
  const int clip = parts.add_rotation_animation("walk", {0.0f, 0.5f, 1.0f},
                                                {{arm_node, gltf_keys({id, r1, id})}, {arm_node + 1, gltf_keys({r1, id, r1})}});
  parts.add_rotation_animation("wave", {0.0f, 0.25f}, {{arm_node, gltf_keys({r1, id})}});
  const int times = parts.json["animations"][clip]["samplers"][0]["input"];
  const int moves = parts.add_float_accessor({0, 1, 0, 0.1f, 1, 0, 0.2f, 1, 0}, "VEC3");
  auto& anim = parts.json["animations"][clip];
  anim["samplers"].push_back({{"input", times}, {"output", moves}, {"interpolation", "LINEAR"}});
  anim["channels"].push_back({{"sampler", anim["samplers"].size() - 1}, {"target", {{"node", hips_node}, {"path", "translation"}}}});
  parts.write_glb(dir_ + "/clip.glb");
  const Character clipped = load_ok(dir_ + "/clip.glb");
  ASSERT_EQ(clipped.animations.size(), 2u);

  std::vector<NamedAnimation> repaired = clipped.animations;
  const int arm = clipped.skeleton.find("LeftArm");
  const Quat turned(Eigen::AngleAxisd(-0.3, Vec3::UnitY()));
  for (NamedAnimation& a : repaired) a.keys.rotation[1][arm] = turned;
  ASSERT_TRUE(save_animations(clipped, repaired, dir_ + "/fixed.glb").is_ok());

  const Character fixed = load_ok(dir_ + "/fixed.glb");
  ASSERT_EQ(fixed.animations.size(), 2u);
  for (const NamedAnimation& a : fixed.animations)
    EXPECT_LT(a.keys.rotation[1][arm].angularDistance(turned), 1e-6) << a.name << ": the new keys are written";
  const GltfParts out = GltfParts::read_glb(dir_ + "/fixed.glb");
  expect_everything_read(out);

  const auto& channels = out.json["animations"][0]["channels"];
  const auto translation = std::find_if(channels.begin(), channels.end(),
                                        [](const nlohmann::json& c) { return c["target"]["path"] == "translation"; });
  ASSERT_NE(translation, channels.end()) << "the root's translation is kept";
  EXPECT_EQ((*translation)["target"]["node"], hips_node);
  const auto& sampler = out.json["animations"][0]["samplers"][(*translation)["sampler"].get<int>()];
  EXPECT_EQ(accessor_bytes(out, sampler["output"]), accessor_bytes(parts, moves));
  EXPECT_EQ(accessor_bytes(out, sampler["input"]), accessor_bytes(parts, times));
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

// Animations in written files: a file's own animations survive a written motion or pose, and
// repaired clips (save_animations) replace only their joints' rotation keys, leaving nothing unread.
#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "glb_edit.h"
#include "gltf_write_fixture.h"
#include "io/character.h"
#include "rig/euler.h"

namespace untangle::io {
namespace {

using test::bench;
using test::GltfParts;
using test::GltfWrite;
using test::load_ok;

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

}  // namespace
}  // namespace untangle::io

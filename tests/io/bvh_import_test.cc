// A BVH take as a character: the written file plays the take (the same world positions as the
// take's own forward kinematics, whatever the channel order), its units and capsules are chosen
// as documented, it passes the Khronos validator, and it is the same bytes every time.
#include "io/bvh_import.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "glb_edit.h"
#include "rig/forward_kinematics.h"
#include "support/bvh_take.h"
#include "support/validator_run.h"

namespace untangle::io {
namespace {

BvhImport import_ok(const test::TakeOptions& options, const BvhImportOptions& import_options = {}) {
  auto take = parse_bvh(test::bvh_text(options), "take.bvh");
  EXPECT_TRUE(take.is_ok()) << take.status().message();
  auto imported = import_bvh(*take, import_options);
  EXPECT_TRUE(imported.is_ok()) << imported.status().message();
  return *imported;
}

Character write_and_load(const BvhImport& imported, const std::string& path) {
  const Status s = save_bvh_import(imported, "take", path);
  EXPECT_TRUE(s.is_ok()) << s.message();
  return test::load_ok(path);
}

// The loaded character's world positions at key f, relative to its root.
std::vector<Vec3> played_positions(const Character& ch, int f) {
  const rig::KeyedMotion& keys = ch.animations.at(0).keys;
  VecX q(ch.skeleton.coordinate_count());
  for (int j = 0; j < ch.skeleton.joint_count(); ++j)
    q.segment<3>(3 * j) = rig::coordinates_from_local_rotation(ch.skeleton.joint(j), keys.rotation[f][j]);
  std::vector<Vec3> p = rig::joint_positions(ch.skeleton, q);
  const Vec3 root = p[0];
  for (Vec3& v : p) v -= root;
  return p;
}

TEST(BvhImport, EveryChannelOrderPlaysTheTakesWorldPositions) {
  const std::string dir = test::make_temp_dir("bvh-orders");
  const std::vector<test::TakeJoint> joints = test::take_skeleton();
  struct Variant {
    const char* order;
    bool six;
  };
  for (const Variant v : {Variant{"ZXY", false}, Variant{"XYZ", false}, Variant{"YZX", false}, Variant{"ZYX", true}}) {
    test::TakeOptions options;
    options.order = v.order;
    options.six_channels = v.six;
    const BvhImport imported = import_ok(options);
    const Character ch = write_and_load(imported, dir + "/" + v.order + ".glb");
    ASSERT_EQ(ch.skeleton.joint_count(), static_cast<int>(joints.size()));
    ASSERT_EQ(ch.animations.size(), 1u);
    ASSERT_EQ(ch.animations[0].keys.times.size(), static_cast<size_t>(options.frames));
    for (const int f : {0, 20, 50, 60, 65, 80, 119}) {
      std::vector<Vec3> expected = test::take_world_positions(f, options);
      const Vec3 root = expected[0];
      const std::vector<Vec3> played = played_positions(ch, f);
      for (size_t j = 0; j < joints.size(); ++j) {
        const int k = ch.skeleton.find(joints[j].name);
        ASSERT_GE(k, 0) << joints[j].name;
        // Float rotations in the file: a tenth of a millimetre over a 1.7 m body.
        EXPECT_LT((played[k] - (expected[j] - root)).norm(), 1e-4) << v.order << " frame " << f << " " << joints[j].name;
      }
      EXPECT_LT((imported.root_translation[f] - test::take_root_position(f, options)).norm(), 1e-7) << v.order;  // 9 digits in the file
    }
    if (v.six) EXPECT_FALSE(imported.notes.empty()) << "ignored position channels are reported";
  }
  std::filesystem::remove_all(dir);
}

TEST(BvhImport, TheUnitIsTheOneThatMakesAHumanHeight) {
  struct Case {
    double metres_per_unit;
    const char* unit;
  };
  for (const Case c : {Case{1.0, "metres"}, Case{0.01, "centimetres"}, Case{0.0254, "inches"},
                       Case{0.0254 / 0.45, "CMU units (inches / 0.45)"}, Case{0.001, "millimetres"}}) {
    test::TakeOptions options;
    options.metres_per_unit = c.metres_per_unit;
    options.frames = 2;
    const BvhImport imported = import_ok(options);
    EXPECT_EQ(imported.unit, c.unit);
    EXPECT_NEAR(imported.scale, c.metres_per_unit, 1e-12);
    EXPECT_NEAR(imported.height, 1.68, 0.01) << c.unit;
  }
  test::TakeOptions options;
  options.frames = 2;
  BvhImportOptions given;
  given.scale = 0.1;  // a giant: the user's word wins
  const BvhImport imported = import_ok(options, given);
  EXPECT_EQ(imported.unit, "given by --scale");
  EXPECT_NEAR(imported.height, 1.68 / (0.0254 / 0.45) * 0.1, 0.01);
}

double radius_of(const BvhImport& imported, const std::string& joint) {
  for (const rig::Joint& j : imported.model.joints)
    if (j.name == joint) return j.radius;
  return -1.0;
}

TEST(BvhImport, CapsulesFollowHumanProportionsAndTheRadiusScale) {
  test::TakeOptions options;
  options.frames = 2;
  const BvhImport plain = import_ok(options);
  // Spine1 is the segment Spine -> Spine1 (the trunk), RightHand the forearm's, RightLeg the thigh's.
  EXPECT_GT(radius_of(plain, "Spine1"), radius_of(plain, "RightLeg"));
  EXPECT_GT(radius_of(plain, "RightLeg"), radius_of(plain, "RightHand"));
  EXPECT_GT(radius_of(plain, "RightHand"), radius_of(plain, "RightHandIndex1"));
  BvhImportOptions thick;
  thick.radius_scale = 1.5;
  const BvhImport scaled = import_ok(options, thick);
  for (size_t j = 1; j < plain.model.joints.size(); ++j)
    EXPECT_NEAR(scaled.model.joints[j].radius, 1.5 * plain.model.joints[j].radius, 1e-12) << plain.model.joints[j].name;
  // Every End Site is a tip capsule; the head's is the widest.
  for (const rig::Joint& j : plain.model.joints)
    if (j.name == "Head") EXPECT_GT(j.tip_radius, radius_of(plain, "Spine1") * 0.8);
}

TEST(BvhImport, LikeCopiesRadiiBySameNamedJoints) {
  const std::string dir = test::make_temp_dir("bvh-like");
  test::TakeOptions options;
  options.frames = 2;
  BvhImportOptions thick;
  thick.radius_scale = 1.3;
  const Character like = write_and_load(import_ok(options, thick), dir + "/like.glb");
  BvhImportOptions copy;
  copy.like = &like;
  const BvhImport imported = import_ok(options, copy);
  EXPECT_EQ(imported.radii_from_like, 30);  // every joint but the root
  for (const rig::Joint& j : imported.model.joints) {
    const int k = like.skeleton.find(j.name);
    ASSERT_GE(k, 0);
    if (j.parent >= 0) EXPECT_NEAR(j.radius, like.skeleton.joint(k).radius, 1e-6) << j.name;
  }
  std::filesystem::remove_all(dir);
}

TEST(BvhImport, OutputIsTheSameBytesEveryTime) {
  const std::string dir = test::make_temp_dir("bvh-determinism");
  const BvhImport imported = import_ok({});
  ASSERT_TRUE(save_bvh_import(imported, "take", dir + "/a.glb").is_ok());
  ASSERT_TRUE(save_bvh_import(import_ok({}), "take", dir + "/b.glb").is_ok());
  EXPECT_EQ(test::read_bytes(dir + "/a.glb"), test::read_bytes(dir + "/b.glb"));
  std::filesystem::remove_all(dir);
}

TEST(BvhImport, LoadCharacterOpensATakeDirectly) {
  const std::string dir = test::make_temp_dir("bvh-open");
  const std::string path = dir + "/walk.BVH";
  const std::string text = test::bvh_text({});
  test::write_bytes(path, std::vector<uint8_t>(text.begin(), text.end()));
  auto ch = load_character(path);
  ASSERT_TRUE(ch.is_ok()) << ch.status().message();
  EXPECT_EQ(ch->path, path);
  EXPECT_EQ(ch->skeleton.joint_count(), 31);
  ASSERT_EQ(ch->animations.size(), 1u);
  EXPECT_EQ(ch->animations[0].name, "walk");
  EXPECT_EQ(ch->animations[0].keys.times.size(), 120u);
  EXPECT_TRUE(ch->document != nullptr) << "the character can be written like any other";
  // As the solving commands open it: the same capsules, no skin mesh placed (the import gives every radius).
  auto light = load_character(path, {}, {}, kCapsulesOnly);
  ASSERT_TRUE(light.is_ok()) << light.status().message();
  EXPECT_FALSE(ch->skin.positions.empty());
  EXPECT_TRUE(light->skin.positions.empty());
  ASSERT_EQ(light->skeleton.joint_count(), ch->skeleton.joint_count());
  for (int j = 0; j < ch->skeleton.joint_count(); ++j)
    EXPECT_EQ(light->skeleton.joint(j).radius, ch->skeleton.joint(j).radius) << ch->skeleton.joint(j).name;
  // Only the take is left behind: the temporary glTF is gone.
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
    EXPECT_EQ(entry.path().filename().string().find("untangle-bvh-" + std::to_string(::getpid()) + "-"), std::string::npos);
  const std::string bad = dir + "/bad.bvh";
  test::write_bytes(bad, {'H', 'I'});
  auto refused = load_character(bad);
  ASSERT_FALSE(refused.is_ok());
  EXPECT_NE(refused.status().message().find(bad + ":1:"), std::string::npos) << refused.status().message();
  std::filesystem::remove_all(dir);
}

TEST(BvhImport, ASkeletonThatIsNoHumanGetsCapsulesByBoneLength) {
  const std::string text =
      "HIERARCHY\nROOT Base\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
      " JOINT Link1\n {\n  OFFSET 0 80 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
      "  JOINT Link2\n  {\n   OFFSET 0 20 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n"
      "   End Site\n   {\n    OFFSET 0 70 0\n   }\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0 0 0 0 0 0 0 10 0 0\n";
  auto take = parse_bvh(text, "arm.bvh");
  ASSERT_TRUE(take.is_ok()) << take.status().message();
  auto imported = import_bvh(*take, {});
  ASSERT_TRUE(imported.is_ok()) << imported.status().message();
  EXPECT_EQ(imported->unit, "centimetres");
  EXPECT_NEAR(imported->model.joints[2].radius, 0.2 * 0.2, 1e-9);  // a fifth of the 20 cm bone
  EXPECT_NEAR(imported->model.joints[1].radius, 0.042 * 1.7, 1e-9);  // the 80 cm bone's: no thicker than a thigh
  EXPECT_FALSE(imported->notes.empty());
}

class BvhValidator : public ::testing::Test {};

TEST_F(BvhValidator, TheImportedCharacterHasNoErrorsWarningsOrInfos) {
  if (!test::validator_ready()) GTEST_SKIP() << "node or gltf-validator missing: run third_party/install-deps.sh";
  const std::string dir = test::make_temp_dir("bvh-validate");
  const std::string file = dir + "/take.glb";
  ASSERT_TRUE(save_bvh_import(import_ok({}), "take", file).is_ok());
  const std::string out = test::validator_report(file);
  EXPECT_NE(out.find("0 errors, 0 warnings, 0 infos"), std::string::npos) << out;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace untangle::io

// Bad input never crashes the loader: every broken file gives a status naming the file and what
// is wrong. The broken files are made here from the bench rig, in a temp dir (the parts Untangle
// only carries over into what it writes: carried_parts_test.cc).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <random>

#include "glb_edit.h"
#include "load_errors_fixture.h"
#include "io/character.h"

namespace untangle::io {
namespace {

using test::bench;
using test::GltfParts;

using test::LoadErrors;

TEST_F(LoadErrors, MissingFile) { expect_error(dir_ + "/nothing.glb", StatusCode::kNotFound, {"no such file"}); }

TEST_F(LoadErrors, Directory) { expect_error(dir_, StatusCode::kIoError, {"directory"}); }

TEST_F(LoadErrors, TextFileIsNotGltf) {
  test::write_bytes(dir_ + "/notes.glb", {'h', 'e', 'l', 'l', 'o', '\n'});
  expect_error(dir_ + "/notes.glb", StatusCode::kInvalidInput, {"not a glTF file"});
  test::write_bytes(dir_ + "/empty.gltf", {});
  expect_error(dir_ + "/empty.gltf", StatusCode::kInvalidInput, {"empty"});
}

TEST_F(LoadErrors, JsonThatIsNotGltf) {
  const std::string text = "{\"hello\": [1, 2, 3]}";
  test::write_bytes(dir_ + "/x.gltf", std::vector<uint8_t>(text.begin(), text.end()));
  expect_error(dir_ + "/x.gltf", StatusCode::kInvalidInput, {"not a valid glTF"});
  const std::string broken = "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [";
  test::write_bytes(dir_ + "/y.gltf", std::vector<uint8_t>(broken.begin(), broken.end()));
  expect_error(dir_ + "/y.gltf", StatusCode::kInvalidInput, {"not a valid glTF"});
}

TEST_F(LoadErrors, TruncatedGlb) {
  std::vector<uint8_t> bytes = test::read_bytes(bench("rig.glb"));
  uint32_t json_length;
  std::memcpy(&json_length, bytes.data() + 12, 4);
  // Cut in the JSON chunk, header untouched: the file is shorter than the header says.
  std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + 20 + json_length / 2);
  test::write_bytes(dir_ + "/cut.glb", cut);
  expect_error(dir_ + "/cut.glb", StatusCode::kInvalidInput, {"truncated"});
  // Same cut with the header's length fixed up to match: the JSON chunk itself is cut.
  const uint32_t size = static_cast<uint32_t>(cut.size());
  std::memcpy(cut.data() + 8, &size, 4);
  test::write_bytes(dir_ + "/cut_json.glb", cut);
  expect_error(dir_ + "/cut_json.glb", StatusCode::kInvalidInput, {"JSON chunk"});
  // Cut in the BIN chunk, header fixed up.
  std::vector<uint8_t> cut_bin(bytes.begin(), bytes.end() - 1000);
  const uint32_t bin_size = static_cast<uint32_t>(cut_bin.size());
  std::memcpy(cut_bin.data() + 8, &bin_size, 4);
  test::write_bytes(dir_ + "/cut_bin.glb", cut_bin);
  expect_error(dir_ + "/cut_bin.glb", StatusCode::kInvalidInput, {"BIN chunk"});
  // Only the magic.
  test::write_bytes(dir_ + "/magic.glb", {'g', 'l', 'T', 'F', 2, 0});
  expect_error(dir_ + "/magic.glb", StatusCode::kInvalidInput, {"truncated"});
}

TEST_F(LoadErrors, NanRotationLiteral) {
  // JSON has no NaN: writers that emit one produce a file no parser accepts.
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  parts.json["nodes"][1]["rotation"] = {12345.5, 0.0, 0.0, 1.0};
  std::string text = parts.json.dump();
  text.replace(text.find("12345.5"), 7, "NaN");
  parts.json = nlohmann::json::object();
  const std::string path = dir_ + "/nan.gltf";
  test::write_bytes(path, std::vector<uint8_t>(text.begin(), text.end()));
  expect_error(path, StatusCode::kInvalidInput, {"not a valid glTF"});
}

TEST_F(LoadErrors, InfiniteOrAbsurdRotation) {
  // 1e999 overflows the JSON parser; 1e300 parses but is no rotation.
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  parts.json["nodes"][parts.node("Spine")]["rotation"] = {12345.5, 0.0, 0.0, 1.0};
  parts.write_glb(dir_ + "/big.glb");
  std::vector<uint8_t> bytes = test::read_bytes(dir_ + "/big.glb");
  std::string all(bytes.begin(), bytes.end());
  all.replace(all.find("12345.5"), 7, "1.0e999");  // same length: the chunk sizes stay right
  test::write_bytes(dir_ + "/inf.glb", std::vector<uint8_t>(all.begin(), all.end()));
  expect_error(dir_ + "/inf.glb", StatusCode::kInvalidInput, {"not a valid glTF"});
  expect_variant_error([](GltfParts& p) { p.json["nodes"][p.node("Spine")]["rotation"] = {1e300, 0.0, 0.0, 1.0}; },
                       {"'Spine'", "rotation"});
  expect_variant_error([](GltfParts& p) { p.json["nodes"][p.node("Spine")]["rotation"] = {0.0, 0.0, 0.0, 0.0}; },
                       {"'Spine'", "zero rotation"});
  expect_variant_error([](GltfParts& p) { p.json["nodes"][p.node("Neck")]["translation"] = {0.0, 1e200, 0.0}; },
                       {"'Neck'", "translation"});
  expect_variant_error([](GltfParts& p) { p.json["nodes"][p.node("Neck")]["rotation"] = {0.0, 0.0, 1.0}; },
                       {"'Neck'", "rotation of 3 numbers"});
}

TEST_F(LoadErrors, NoSkin) {
  expect_variant_error(
      [](GltfParts& p) {
        p.json.erase("skins");
        p.json["nodes"][22].erase("skin");
      },
      {"has no skin: Untangle needs a rigged character"});
}

// A skin's joint list names nodes; one that is not there is refused whether or not the skin has
// inverse bind matrices (without them it was not checked: a fuzzer finding, an out-of-bounds write).
TEST_F(LoadErrors, SkinJointThatIsNoNodeIsRefusedWithOrWithoutInverseBindMatrices) {
  expect_variant_error([](GltfParts& p) { p.json["skins"][0]["joints"][3] = 999; },
                       {"lists joint node 999, which does not exist"});
  expect_variant_error(
      [](GltfParts& p) {
        p.json["skins"][0].erase("inverseBindMatrices");
        p.json["skins"][0]["joints"][3] = 999;
      },
      {"lists joint node 999, which does not exist"});
  expect_variant_error(
      [](GltfParts& p) {
        p.json["skins"][0].erase("inverseBindMatrices");
        p.json["skins"][0]["joints"][3] = -1;
      },
      {"lists joint node -1, which does not exist"});
}

TEST_F(LoadErrors, TwoRootJoints) {
  expect_variant_error([](GltfParts& p) { p.json["nodes"][0]["children"] = {1, 18}; }, {"do not hang under one joint", "'Hips'", "'LeftUpLeg'"});
}

TEST_F(LoadErrors, ChildWithTwoParents) {
  expect_variant_error([](GltfParts& p) { p.json["nodes"][1]["children"] = {2, 14}; }, {"child of both"});
  expect_variant_error([](GltfParts& p) { p.json["nodes"][5]["children"] = {0}; }, {"Hips"});
}

TEST_F(LoadErrors, MalformedExtras) {
  expect_variant_error(
      [](GltfParts& p) {
        p.json["nodes"][p.node("Spine")]["extras"]["limits_deg"] = {{-30, 60}, {-30}, {-30, 30}};
      },
      {"'Spine'", "limits_deg"});
  expect_variant_error([](GltfParts& p) { p.json["nodes"][p.node("Neck")]["extras"]["limits_deg"] = {{30, -30}, {0, 0}, {0, 0}}; },
                       {"'Neck'", "lo <= hi"});
  expect_variant_error([](GltfParts& p) { p.json["nodes"][p.node("Head")]["extras"]["radius"] = "thick"; },
                       {"'Head'", "extras.radius"});
}

TEST_F(LoadErrors, LimitsGivenAsNothingAreRefused) {
  // tinygltf's extras drop null, [] and {} (at every level): read through them, the joint would
  // silently lose its limits (and get human ones), or its ranges would shift to other axes.
  for (const char* written : {"[]", "{}", "null", "[[-30, 60], [], [0, 0], [0, 0]]", "[[-30, 60], null, [0, 0], [0, 0]]",
                              "[[-30, 60], [null, 5], [0, 0]]", "[[], [], []]"}) {
    SCOPED_TRACE(written);
    // Beside another member of extras, and alone (then tinygltf drops the extras as a whole).
    for (const bool alone : {false, true}) {
      GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
      auto& extras = parts.json["nodes"][parts.node("Spine")]["extras"];
      if (alone) extras = nlohmann::json::object();
      extras["limits_deg"] = nlohmann::json::parse(written);
      const std::string path = dir_ + "/limits.glb";
      parts.write_glb(path);
      expect_error(path, StatusCode::kInvalidInput, {"'Spine'", "extras.limits_deg must be"});
    }
    // With the key written with an escape, which JSON reads as the same key: the reader skips
    // extras whose text never spells the key, and must judge this one.
    GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
    parts.json["nodes"][parts.node("Spine")]["extras"]["limits_deg"] = nlohmann::json::parse(written);
    std::string text = parts.json.dump();
    const size_t at = text.find("\"limits_deg\"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 12, "\"limits\\u005fdeg\"");
    const std::string path = dir_ + "/limits_escaped.glb";
    test::write_glb_json_text(path, text, parts.bin);
    expect_error(path, StatusCode::kInvalidInput, {"'Spine'", "extras.limits_deg must be"});
  }
}

TEST_F(LoadErrors, NegativeScaleOnTheSkeletonIsRefused) {
  // On a joint: the scale's absolute values are uniform, so it passed for a scale of 1/3 before.
  for (const nlohmann::json scale : {nlohmann::json{-1.0, 1.0, 1.0}, nlohmann::json{-1.0, -1.0, -1.0},
                                     nlohmann::json{-1.0, -1.0, 1.0}}) {
    SCOPED_TRACE(scale.dump());
    expect_variant_error([&](GltfParts& p) { p.json["nodes"][p.node("Spine")]["scale"] = scale; },
                         {"'Spine' (a joint)", "negative scale"});
    // Above the root (an armature), even when two negatives make a rotation.
    expect_variant_error(
        [&](GltfParts& p) {
          p.json["nodes"].push_back({{"name", "Armature"}, {"children", {0}}, {"scale", scale}});
          p.json["scenes"][0]["nodes"] = {23, 22};
        },
        {"'Armature' (above the skeleton's joints)", "negative scale"});
  }
  // Nodes outside the skeleton may mirror: the skinned mesh's own node plays no part in skinning.
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  parts.json["nodes"][parts.node("Body")]["scale"] = {-1.0, 1.0, 1.0};
  parts.write_glb(dir_ + "/mirrored_mesh_node.glb");
  EXPECT_EQ(test::load_ok(dir_ + "/mirrored_mesh_node.glb").skeleton.joint_count(), 22);
}

TEST_F(LoadErrors, TopLevelMembersOfTheWrongKind) {
  // tinygltf skips them without a word: "animations": {} read as a file without animations.
  expect_variant_error([](GltfParts& p) { p.json["animations"] = nlohmann::json::object(); },
                       {"top-level 'animations' is an object, where glTF 2.0 wants an array"});
  expect_variant_error([](GltfParts& p) { p.json["skins"] = "Armature"; }, {"'skins' is a string"});
  expect_variant_error([](GltfParts& p) { p.json["nodes"] = nullptr; }, {"'nodes' is null"});
  expect_variant_error([](GltfParts& p) { p.json["scene"] = "0"; }, {"'scene' is a string", "a scene index"});
  expect_variant_error([](GltfParts& p) { p.json["asset"] = {{{"version", "2.0"}}}; }, {"'asset' is an array"});
  // Members glTF does not define are not judged; an empty array is an array.
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  parts.json["animations"] = nlohmann::json::array();
  parts.json["x_vendor"] = {{"nodes", {}}};
  parts.write_glb(dir_ + "/fine.glb");
  EXPECT_TRUE(test::load_ok(dir_ + "/fine.glb").animations.empty());
}

TEST_F(LoadErrors, NonUniformScale) {
  expect_variant_error([](GltfParts& p) { p.json["nodes"][p.node("Spine")]["scale"] = {1.0, 2.0, 1.0}; },
                       {"'Spine'", "non-uniform scale"});
  expect_variant_error(
      [](GltfParts& p) {
        p.json["nodes"].push_back({{"name", "Armature"}, {"children", {0}}, {"scale", {0.01, 0.02, 0.01}}});
        p.json["scenes"][0]["nodes"] = {23, 22};
      },
      {"'Armature'", "non-uniform scale"});
}

TEST_F(LoadErrors, TooManyJoints) {
  // 1,001 joints: the rig's 22 and a chain of 979 more under its head. Refused before the inverse
  // bind matrices are read (they are left for 22 joints).
  expect_variant_error(
      [](GltfParts& p) {
        auto& nodes = p.json["nodes"];
        int parent = p.node("Head");
        for (int i = 0; i < 979; ++i) {
          nodes.push_back({{"name", "Extra" + std::to_string(i)}, {"translation", {0.0, 0.001, 0.0}}});
          const int n = static_cast<int>(nodes.size()) - 1;
          nodes[parent]["children"].push_back(n);
          p.json["skins"][0]["joints"].push_back(n);
          parent = n;
        }
      },
      {"1001 joints", "more than the 1000"});
}

TEST_F(LoadErrors, LongChainOfNodesCostsItsLength) {
  // 200,000 nodes hanging in one chain beside the character: walking up from each of them to the
  // top (to look for cycles) would cost 2e10 steps; the load must take well under a second or two.
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  auto& nodes = parts.json["nodes"];
  const int first = static_cast<int>(nodes.size());
  constexpr int kChain = 200000;
  for (int i = 0; i < kChain; ++i) {
    nodes.push_back(nlohmann::json::object());
    if (i + 1 < kChain) nodes.back()["children"] = {first + i + 1};
  }
  parts.json["scenes"][0]["nodes"].push_back(first);
  const std::string path = dir_ + "/chain.glb";
  parts.write_glb(path);
  const auto start = std::chrono::steady_clock::now();
  const Character c = test::load_ok(path);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  EXPECT_EQ(c.skeleton.joint_count(), 22);
  // Closed into a ring, the chain is still found out, and named where the walk came round.
  nodes.back()["children"] = {first};
  parts.write_glb(path);
  expect_error(path, StatusCode::kInvalidInput, {"node " + std::to_string(first) + " lies on a cycle"});
}

TEST_F(LoadErrors, AnimationKeysNotIncreasing) {
  expect_variant_error(
      [](GltfParts& p) {
        const int t = p.add_float_accessor({0.f, 1.f, 1.f}, "SCALAR", true);
        const int r = p.add_float_accessor({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, "VEC4");
        p.json["animations"] = {{{"samplers", {{{"input", t}, {"output", r}}}},
                                 {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "rotation"}}}}}}}};
      },
      {"not strictly increasing"});
}

TEST_F(LoadErrors, RandomCorruptionNeverCrashes) {
  // A fixed-seed sample of damaged rigs (bytes changed in the JSON or binary chunk, some files cut
  // short): each one loads or fails with a message naming the file, and whatever loads can be saved.
  // Run under the sanitize preset, this is the "never crashes" check.
  const std::vector<uint8_t> original = test::read_bytes(bench("rig.glb"));
  uint32_t json_length;
  std::memcpy(&json_length, original.data() + 12, 4);
  const size_t json_end = 20 + json_length;
  std::mt19937 rng(20240601);
  const std::string path = dir_ + "/damaged.glb";
  int loaded = 0, refused = 0;
  for (int it = 0; it < 150; ++it) {
    std::vector<uint8_t> b = original;
    const char glyphs[] = "0123456789-.e,:[]{}\"";
    for (int f = 0, flips = 1 + static_cast<int>(rng() % 3); f < flips; ++f) {
      if (rng() % 2 == 0) {
        b[rng() % json_end] = static_cast<uint8_t>(glyphs[rng() % (sizeof(glyphs) - 1)]);
      } else {
        b[rng() % b.size()] = static_cast<uint8_t>(rng());
      }
    }
    if (rng() % 8 == 0) b.resize(rng() % b.size());
    test::write_bytes(path, b);
    auto c = load_character(path);
    if (c.is_ok()) {
      ++loaded;
      // Saving may refuse damage the loader never read (an unused buffer view), but only with a message.
      const Status s = save_pose(*c, c->pose, dir_ + "/resaved.glb");
      if (!s.is_ok()) EXPECT_FALSE(s.message().empty());
    } else {
      ++refused;
      EXPECT_EQ(c.status().message().rfind(path, 0), 0u) << c.status().message();
    }
  }
  EXPECT_GT(loaded, 0);  // harmless damage (a digit of a weight) still loads
  EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace untangle::io

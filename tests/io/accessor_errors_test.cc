// What accessors hold, as the loader checks it: numbers that are not finite, accessors and views
// past their buffers or on the wrong view, sparse storage, joints and indices out of range. Each
// broken file is a variant of the bench rig (load_errors_fixture.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <optional>

#include "glb_edit.h"
#include "io/character.h"
#include "load_errors_fixture.h"

namespace untangle::io {
namespace {

using test::bench;
using test::GltfParts;
using test::LoadErrors;

TEST_F(LoadErrors, NanInBindMatrices) {
  expect_variant_error(
      [&](GltfParts& p) {
        const float nan = std::numeric_limits<float>::quiet_NaN();
        std::memcpy(p.bin.data() + data_offset(p, 5, 64, 3) + 4 * 12, &nan, 4);  // translation x of joint 3
      },
      {"accessor 5", "inverse bind matrices", "NaN"});
}

TEST_F(LoadErrors, InfinityInPositions) {
  expect_variant_error(
      [&](GltfParts& p) {
        const float inf = std::numeric_limits<float>::infinity();
        std::memcpy(p.bin.data() + data_offset(p, 0, 12, 100) + 4, &inf, 4);
      },
      {"accessor 0", "POSITION", "element 100"});
}

TEST_F(LoadErrors, AccessorPastItsBufferView) {
  expect_variant_error([](GltfParts& p) { p.json["accessors"][5]["count"] = 1000; }, {"accessor 5", "reaches past"});
  expect_variant_error([](GltfParts& p) { p.json["accessors"][0]["byteOffset"] = 25200; }, {"accessor 0", "reaches past"});
}

TEST_F(LoadErrors, AccessorOnTheWrongBufferViewIsRefusedNamingIt) {
  // The rig's NORMAL is accessor 1; views 2, 3 and 4 hold its joints, weights and indices. Untangle
  // does not read normals, but writes them back: before, each of these was written on silently.
  const std::string normal = "accessor 1 (NORMAL of mesh 0";
  expect_variant_error([](GltfParts& p) { p.json["accessors"][1]["bufferView"] = 2; },
                       {normal, "reaches past the end of buffer view 2"});
  expect_variant_error([](GltfParts& p) { p.json["accessors"][1]["bufferView"] = 4; },
                       {normal, "buffer view 4 holds indices"});
  expect_variant_error([](GltfParts& p) { p.json["accessors"][1]["bufferView"] = 3; },
                       {normal, "holds a normal of length", "right buffer view"});
  expect_variant_error([](GltfParts& p) { p.json["accessors"][1]["count"] = 2000; }, {normal, "2000 elements for 2100 vertices"});
  expect_variant_error([](GltfParts& p) { p.json["accessors"][1]["type"] = "VEC4"; }, {normal, "VEC4 of float"});
  // Inverse bind matrices (accessor 5) fewer than the joints, and an animation's values off its keys.
  expect_variant_error([](GltfParts& p) { p.json["accessors"][5]["count"] = 21; }, {"accessor 5", "21 matrices for 22 joints"});
  expect_variant_error(
      [](GltfParts& p) {
        const int t = p.add_float_accessor({0.f, 1.f}, "SCALAR", true);
        const int v = p.add_float_accessor({0, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC3");
        p.json["animations"] = {{{"samplers", {{{"input", t}, {"output", v}}}},
                                 {"channels", {{{"sampler", 0}, {"target", {{"node", 22}, {"path", "translation"}}}}}}}};
      },
      {"values of animation 0 sampler 0", "3 elements for 2 keys"});
}

// Morph targets are carried over into what Untangle writes, so a broken one is refused when the
// file is read, naming it: before, the file loaded, solved, and only its write failed.
TEST_F(LoadErrors, MorphTargetsAreCheckedWhenTheFileIsRead) {
  const std::string target = "morph target 0 of mesh 0 'Body' primitive 0";
  auto with_target = [](const std::function<int(GltfParts&)>& accessor) {
    return [accessor](GltfParts& p) {
      p.json["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", accessor(p)}}};
      p.json["meshes"][0]["weights"] = {0.0};
    };
  };
  expect_variant_error(with_target([](GltfParts&) { return 99; }),
                       {"accessor 99 (POSITION of " + target, "does not exist"});
  expect_variant_error(with_target([](GltfParts&) { return 5; }),
                       {"accessor 5 (POSITION of " + target, "MAT4 of float"});
  expect_variant_error(with_target([](GltfParts& p) {
                         return p.add_float_accessor({0, 0, 0, 0, 0, 0}, "VEC3", true);
                       }),
                       {"(POSITION of " + target + ") has 2 elements for 2100 vertices"});

  // A sound one (no displacement) loads, and a pose written from it keeps it.
  const std::optional<GltfParts> written = written_back(
      with_target([](GltfParts& p) { return p.add_float_accessor(std::vector<float>(3 * 2100, 0.f), "VEC3", true); }));
  ASSERT_TRUE(written);
  const auto& targets = written->json["meshes"][0]["primitives"][0]["targets"];
  ASSERT_EQ(targets.size(), 1u);
  EXPECT_EQ(written->json["accessors"][targets[0]["POSITION"].get<int>()]["count"], 2100);
}

// A morph target as Blender writes shape keys: sparse, substituting a few vertices' displacements
// (here 2 of 2100). It loads and is written back as it was; sparse indices out of order or past the
// vertices are refused naming the target. (Sparse data Untangle reads, such as a skin, still is.)
TEST_F(LoadErrors, SparseMorphTargetsLoadAndBrokenOnesAreRefused) {
  auto sparse_target = [](std::vector<uint32_t> indices) {
    return [indices](GltfParts& p) {
      const int values = p.add_float_accessor({0.f, 0.f, 0.01f, 0.f, 0.f, 0.02f}, "VEC3");
      while (p.bin.size() % 4) p.bin.push_back(0);
      const size_t offset = p.bin.size();
      const auto* bytes = reinterpret_cast<const uint8_t*>(indices.data());
      p.bin.insert(p.bin.end(), bytes, bytes + 4 * indices.size());
      p.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", 4 * indices.size()}});
      p.json["accessors"].push_back(
          {{"componentType", 5126},
           {"count", 2100},
           {"type", "VEC3"},
           {"min", {0.0, 0.0, 0.0}},
           {"max", {0.0, 0.0, 0.02}},
           {"sparse",
            {{"count", indices.size()},
             {"indices", {{"bufferView", p.json["bufferViews"].size() - 1}, {"componentType", 5125}}},
             {"values", {{"bufferView", p.json["accessors"][values]["bufferView"]}}}}}});
      p.json["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", p.json["accessors"].size() - 1}}};
      p.json["meshes"][0]["weights"] = {0.0};
    };
  };
  const std::string target = "(POSITION of morph target 0 of mesh 0 'Body' primitive 0)";
  expect_variant_error(sparse_target({9, 5}), {target, "sparse indices are not increasing below 2100"});
  expect_variant_error(sparse_target({5, 2100}), {target, "sparse indices are not increasing below 2100"});

  const std::optional<GltfParts> written = written_back(sparse_target({5, 9}));
  ASSERT_TRUE(written);
  const int kept = written->json["meshes"][0]["primitives"][0]["targets"][0]["POSITION"];
  const auto& sparse = written->json["accessors"][kept]["sparse"];
  ASSERT_EQ(sparse["count"], 2);
  const auto& view = written->json["bufferViews"][sparse["indices"]["bufferView"].get<int>()];
  uint32_t at[2];
  std::memcpy(
      at, written->bin.data() + view.value("byteOffset", size_t(0)) + sparse["indices"].value("byteOffset", size_t(0)),
      8);
  EXPECT_EQ(at[0], 5u);
  EXPECT_EQ(at[1], 9u);
}

// Animation channels Untangle does not read but writes back: morph weights need a node whose mesh
// has morph targets, one value per target per key; a path glTF does not define is carried over
// (the validator warns about it), where before its values were judged as a translation's and the
// file refused with a message about the accessor's type.
TEST_F(LoadErrors, WeightChannelsMatchTheirTargetsAndUnknownPathsAreCarried) {
  auto channel = [](const std::string& target_path, int node, std::vector<float> values) {
    return [=](GltfParts& p) {
      const int times = p.add_float_accessor({0.f, 1.f}, "SCALAR", true);
      const int out = p.add_float_accessor(values, "SCALAR");
      p.json["animations"] = {{{"samplers", {{{"input", times}, {"output", out}}}},
                               {"channels", {{{"sampler", 0}, {"target", {{"node", node}, {"path", target_path}}}}}}}};
    };
  };
  auto with_target = [](GltfParts& p) {
    p.json["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", 0}}};
    p.json["meshes"][0]["weights"] = {0.0};
  };
  expect_variant_error(channel("weights", 0, {0.f, 1.f}),
                       {"animation 0 channel 0 animates the morph weights of node 0 'Hips', which has no morph targets"});
  expect_variant_error(
      [&](GltfParts& p) {
        with_target(p);
        channel("weights", 22, {0.f, 1.f, 0.f, 1.f})(p);  // node 22 holds the mesh
      },
      {"has 4 elements for 2 keys of 1 morph targets"});
  const std::optional<GltfParts> weights = written_back([&](GltfParts& p) {
    with_target(p);
    channel("weights", 22, {0.f, 1.f})(p);
  });
  ASSERT_TRUE(weights);
  EXPECT_EQ(weights->json["animations"][0]["channels"][0]["target"]["path"], "weights");
  const std::optional<GltfParts> unknown = written_back(channel("wiggle", 3, {0.f, 1.f}));
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->json["animations"][0]["channels"][0]["target"]["path"], "wiggle");
}

TEST_F(LoadErrors, BufferViewPastItsBuffer) {
  expect_variant_error([](GltfParts& p) { p.json["bufferViews"][3]["byteOffset"] = 140000; }, {"buffer view 3"});
}

TEST_F(LoadErrors, AccessorThatDoesNotExist) {
  expect_variant_error([](GltfParts& p) { p.json["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = 99; },
                       {"accessor 99", "does not exist"});
}

TEST_F(LoadErrors, SparseAccessor) {
  expect_variant_error(
      [](GltfParts& p) {
        p.json["accessors"][0]["sparse"] = {{"count", 1},
                                            {"indices", {{"bufferView", 4}, {"componentType", 5125}}},
                                            {"values", {{"bufferView", 0}}}};
      },
      {"accessor 0", "sparse"});
}

TEST_F(LoadErrors, WeightedJointOutsideTheSkin) {
  expect_variant_error(
      [&](GltfParts& p) {
        const uint16_t bad = 99;  // JOINTS_0 is unsigned short; vertex 7's first influence
        std::memcpy(p.bin.data() + data_offset(p, 2, 8, 7), &bad, 2);
        const float one = 1.0f;
        std::memcpy(p.bin.data() + data_offset(p, 3, 16, 7), &one, 4);
      },
      {"vertex 7", "skin joint 99"});
}

TEST_F(LoadErrors, IndexPastTheVertices) {
  expect_variant_error(
      [&](GltfParts& p) {
        const uint32_t bad = 5000;
        std::memcpy(p.bin.data() + data_offset(p, 4, 4, 10), &bad, 4);
      },
      {"indices", "5000"});
}

}  // namespace
}  // namespace untangle::io

// What Untangle does not read but writes back into every file it makes: references between
// objects, morph weights, the glTF version, required extensions, skins no mesh uses, and animation
// channels it reads only one of. Each is refused naming it when the file is read (load_errors_test.cc
// has the files that are broken in what Untangle reads itself).
#include <gtest/gtest.h>

#include "glb_edit.h"
#include "io/character.h"
#include "load_errors_fixture.h"

namespace untangle::io {
namespace {

using test::bench;
using test::GltfParts;
using test::LoadErrors;

TEST_F(LoadErrors, SkinJointsWithoutACommonRootAreRefused) {
  // A skin no mesh uses is written back too: glTF asks that its joints hang under one node.
  expect_variant_error(
      [](GltfParts& p) {
        p.json["skins"].push_back({{"joints", {p.node("Hips"), p.node("Body")}}});
      },
      {"the joints of skin 1 share no root node"});
}

TEST_F(LoadErrors, TwoRotationChannelsOfOneJointAreRefused) {
  // A player may play either: a clip checked on the first (the one read before) could pass a limb
  // through the body on the second.
  expect_variant_error(
      [](GltfParts& p) {
        const int t = p.add_float_accessor({0.f, 1.f}, "SCALAR", true);
        const int first = p.add_float_accessor({0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}, "VEC4");
        const int second = p.add_float_accessor({0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.7071f, 0.7071f}, "VEC4");
        const int moved = p.add_float_accessor({0.f, 0.f, 0.f, 0.f, 0.01f, 0.f}, "VEC3");
        const int spine = p.node("Spine");
        p.json["animations"] = {{{"name", "sway"},
                                 {"samplers",
                                  {{{"input", t}, {"output", first}},
                                   {{"input", t}, {"output", moved}},
                                   {{"input", t}, {"output", second}}}},
                                 {"channels",
                                  {{{"sampler", 0}, {"target", {{"node", spine}, {"path", "rotation"}}}},
                                   {{"sampler", 1}, {"target", {{"node", p.node("Head")}, {"path", "translation"}}}},
                                   {{"sampler", 2}, {"target", {{"node", spine}, {"path", "rotation"}}}}}}}};
      },
      {"animation 'sway' channel 2", "'Spine'", "as channel 0 does", "one channel per node and property"});
}

// References Untangle does not follow but writes back: each must name an object the file has, or
// the file is refused naming it (they were carried into every file written, which the validator
// then failed).
TEST_F(LoadErrors, BrokenReferencesAreRefusedNamingThem) {
  auto material = [](GltfParts& p) { p.json["meshes"][0]["primitives"][0]["material"] = 0; };
  expect_variant_error([](GltfParts& p) { p.json["meshes"][0]["primitives"][0]["material"] = 7; },
                       {"mesh 0 'Body' primitive 0 uses material 7, which does not exist (the file has 0 materials)"});
  expect_variant_error(
      [&](GltfParts& p) {
        material(p);
        p.json["materials"] = {{{"normalTexture", {{"index", 3}}}}};
      },
      {"material 0 (normal map) uses texture 3", "the file has 0 textures"});
  expect_variant_error(
      [&](GltfParts& p) {
        material(p);
        p.json["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
        p.json["textures"] = {{{"source", 4}}};
      },
      {"texture 0 uses image 4, which does not exist (the file has 0 images)"});
  expect_variant_error([](GltfParts& p) { p.json["scenes"][0]["nodes"].push_back(77); }, {"scene 0 uses node 77"});
  expect_variant_error([](GltfParts& p) { p.json["skins"][0]["skeleton"] = 88; },
                       {"skin 0 (its skeleton root) uses node 88"});
  expect_variant_error([](GltfParts& p) { p.json["nodes"][p.node("Neck")]["camera"] = 0; },
                       {"node", "'Neck' uses camera 0, which does not exist (the file has 0 cameras)"});
  expect_variant_error([](GltfParts& p) { p.json["meshes"][0]["primitives"][0]["mode"] = 9; },
                       {"mesh 0 'Body' primitive 0 has mode 9, which glTF does not define"});
  // The skinned mesh's node, which the skin reader then reads on the strength of these checks.
  expect_variant_error([](GltfParts& p) { p.json["nodes"][p.node("Body")]["skin"] = 5; },
                       {"'Body' uses skin 5, which does not exist (the file has 1 skin)"});
  expect_variant_error([](GltfParts& p) { p.json["nodes"][p.node("Body")]["mesh"] = 9; },
                       {"'Body' uses mesh 9, which does not exist (the file has 1 mesh)"});
}

// Morph weights and targets that do not agree, and a glTF version other than 2: the validator's
// errors in every file Untangle would write from them.
TEST_F(LoadErrors, MorphWeightsOffTheirTargetsAndOtherVersionsAreRefused) {
  auto one_target = [](GltfParts& p) { p.json["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", 0}}}; };
  expect_variant_error(
      [&](GltfParts& p) {
        one_target(p);
        p.json["meshes"][0]["weights"] = {0.0, 1.0};
      },
      {"mesh 0 'Body' has 2 morph weights for 1 morph target"});
  expect_variant_error(
      [&](GltfParts& p) {
        one_target(p);
        nlohmann::json second = p.json["meshes"][0]["primitives"][0];
        second.erase("targets");
        p.json["meshes"][0]["primitives"].push_back(second);
      },
      {"mesh 0 'Body' primitive 1 has 0 morph targets where primitive 0 has 1"});
  expect_variant_error([](GltfParts& p) { p.json["nodes"][p.node("Neck")]["weights"] = {0.5}; },
                       {"'Neck' has morph weights but no mesh"});
  expect_variant_error([](GltfParts& p) { p.json["asset"]["version"] = "3.0"; },
                       {"asset.version is \"3.0\": Untangle reads glTF 2.0"});
}

// A required extension changes what the data means (glTF 2.0, 3.12): one that stores geometry
// another way is refused by name, where before the file loaded and its skin read as zeros; one of
// materials or textures, which Untangle carries over untouched, is not.
TEST_F(LoadErrors, RequiredExtensionsUntangleDoesNotReadAreRefused) {
  for (const char* extension :
       {"KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_mesh_quantization", "EXT_unknown"}) {
    SCOPED_TRACE(extension);
    expect_variant_error(
        [&](GltfParts& p) {
          p.json["extensionsUsed"] = {extension};
          p.json["extensionsRequired"] = {extension};
        },
        {std::string("requires the glTF extension ") + extension + ", which Untangle does not read"});
  }
  expect_variant_error([](GltfParts& p) { p.json["extensionsRequired"] = {"KHR_texture_basisu"}; },
                       {"requires the extension KHR_texture_basisu without listing it in extensionsUsed"});
  GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
  parts.json["extensionsUsed"] = {"KHR_texture_basisu"};
  parts.json["extensionsRequired"] = {"KHR_texture_basisu"};
  const std::string path = dir_ + "/basisu.glb";
  parts.write_glb(path);
  const StatusOr<Character> loaded = load_character(path);
  EXPECT_TRUE(loaded.is_ok()) << loaded.status().message();
}

}  // namespace
}  // namespace untangle::io

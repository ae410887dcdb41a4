#pragma once
// The fixture of the loader's bad-input tests (load_errors_test.cc: files and structure;
// accessor_errors_test.cc: what accessors hold): broken variants of the bench rig, written to a
// temp dir, must fail with a status that starts with the file's path and names the problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "glb_edit.h"
#include "io/character.h"

namespace untangle::test {

class LoadErrors : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("errors"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Loads `path` and checks it fails with `code` and a message holding the path and `words`;
  // loading without the skin mesh (io::LoadParts, as the solving commands do) fails alike.
  void expect_error(const std::string& path, StatusCode code, std::vector<std::string> words) {
    auto c = io::load_character(path);
    ASSERT_FALSE(c.is_ok()) << path << " loaded";
    EXPECT_EQ(c.status().code(), code) << c.status().message();
    const std::string& m = c.status().message();
    EXPECT_EQ(m.rfind(path, 0), 0u) << "message must start with the path: " << m;
    for (const std::string& w : words) EXPECT_NE(m.find(w), std::string::npos) << "'" << w << "' not in: " << m;
    auto light = io::load_character(path, {}, {}, io::kCapsulesOnly);
    ASSERT_FALSE(light.is_ok()) << path << " loaded without its skin mesh";
    EXPECT_EQ(light.status().message(), m);
  }

  // A variant of the rig: edit its JSON/binary, write it, expect the error.
  void expect_variant_error(const std::function<void(GltfParts&)>& edit, std::vector<std::string> words) {
    GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
    edit(parts);
    const std::string path = dir_ + "/variant.glb";
    parts.write_glb(path);
    expect_error(path, StatusCode::kInvalidInput, std::move(words));
  }

  // A variant of the rig that loads: edit it, load it, write a pose of it back and return what was
  // written (nothing, after a failure, when the variant does not load or write).
  std::optional<GltfParts> written_back(const std::function<void(GltfParts&)>& edit) {
    GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
    edit(parts);
    const std::string path = dir_ + "/variant.glb", out = dir_ + "/written.glb";
    parts.write_glb(path);
    const StatusOr<io::Character> loaded = io::load_character(path);
    if (!loaded.is_ok()) {
      ADD_FAILURE() << loaded.status().message();
      return std::nullopt;
    }
    if (const Status s = io::save_pose(*loaded, loaded->pose, out); !s.is_ok()) {
      ADD_FAILURE() << s.message();
      return std::nullopt;
    }
    return GltfParts::read_glb(out);
  }

  // Byte offset in the binary buffer of element `element` of accessor `a` (tightly packed views).
  static size_t data_offset(const GltfParts& p, int a, size_t element_bytes, size_t element) {
    const auto& acc = p.json["accessors"][a];
    const auto& view = p.json["bufferViews"][acc["bufferView"].get<int>()];
    return view.value("byteOffset", size_t(0)) + acc.value("byteOffset", size_t(0)) + element * element_bytes;
  }

  std::string dir_;
};

}  // namespace untangle::test

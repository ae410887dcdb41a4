#pragma once
// Test helper: a glTF file as editable JSON plus one binary buffer, read from a .glb (the bench
// files) and written back as .glb, embedded .gltf or .gltf + external .bin. Lets the tests make
// variants of the real rig (and broken files) without shipping any.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/character.h"

namespace untangle::test {

struct GltfParts {
  nlohmann::json json;
  std::vector<uint8_t> bin;  // buffer 0

  static GltfParts read_glb(const std::string& path);  // aborts the test binary on a bad file
  void write_glb(const std::string& path) const;
  void write_gltf_embedded(const std::string& path) const;
  void write_gltf_external(const std::string& path, const std::string& bin_name) const;

  // Appends floats as a new buffer view + accessor ("SCALAR", "VEC4", ...); returns the accessor index.
  int add_float_accessor(const std::vector<float>& values, const std::string& type, bool with_bounds = false);
  // The floats of a tightly packed float accessor in buffer 0, and the same written back in place.
  std::vector<float> accessor_floats(int accessor) const;
  void set_accessor_floats(int accessor, const std::vector<float>& values);
  // Multiplies every inverse bind matrix of `skin` by `left` on the left (IBM <- left * IBM): what
  // an exporter writes when it scales or turns the skeleton's units under an unchanged mesh.
  void premultiply_inverse_binds(int skin, const Mat4& left);
  // Appends an animation `name` with one rotation channel per entry of `channels` (node index,
  // then x, y, z, w per key) on the key times `times` (given min/max, as glTF wants), all with
  // `interpolation`; returns the animation's index.
  int add_rotation_animation(const std::string& name, const std::vector<float>& times,
                             const std::vector<std::pair<int, std::vector<float>>>& channels,
                             const std::string& interpolation = "LINEAR");
  // Makes the bone into `node` `factor` times as long, in the file's pose and in skin 0's bind pose
  // (the node's translation, and the inverse bind matrices of the node and everything below it):
  // another character, as a file that edits only the node would not be (its bind stays).
  void scale_bone(const std::string& node, double factor);
  // Node index by name (-1 when absent).
  int node(const std::string& name) const;
};

std::string base64(const std::vector<uint8_t>& data);

// Writes a .glb from JSON text as it is (for JSON no parser should be asked to hold, such as
// 15,000 nested levels) and buffer 0's bytes.
void write_glb_json_text(const std::string& path, std::string json_text, const std::vector<uint8_t>& bin);

// Writes raw bytes to a file.
void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes);
std::vector<uint8_t> read_bytes(const std::string& path);
std::string read_text(const std::string& path);

// A fresh empty directory under the system temp dir, unique per test.
std::string make_temp_dir(const std::string& tag);

// make_temp_dir, removed again when the test ends (kept when UNTANGLE_KEEP_TEMP is set, to look at).
struct TempDir {
  explicit TempDir(const std::string& tag) : path(make_temp_dir(tag)) {}
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string path;
};

std::string bench(const std::string& relative);

// Loads a file that must load (a failed expectation and an exception otherwise).
io::Character load_ok(const std::string& path);  // UNTANGLE_BENCH_DIR + "/" + relative

}  // namespace untangle::test

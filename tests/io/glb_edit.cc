#include "glb_edit.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace untangle::test {

namespace {

uint32_t u32(const std::vector<uint8_t>& b, size_t at) {
  uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

void put_u32(std::vector<uint8_t>& b, uint32_t v) {
  const auto* p = reinterpret_cast<const uint8_t*>(&v);
  b.insert(b.end(), p, p + 4);
}

}  // namespace

std::string base64(const std::vector<uint8_t>& data) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const uint32_t v = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += table[(v >> s) & 63];
  }
  if (i + 1 == data.size()) {
    const uint32_t v = data[i] << 16;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == data.size()) {
    const uint32_t v = (data[i] << 16) | (data[i + 1] << 8);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::vector<uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string read_text(const std::string& path) {
  const std::vector<uint8_t> b = read_bytes(path);
  return std::string(b.begin(), b.end());
}

void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

GltfParts GltfParts::read_glb(const std::string& path) {
  const std::vector<uint8_t> b = read_bytes(path);
  if (b.size() < 20 || std::memcmp(b.data(), "glTF", 4) != 0) throw std::runtime_error(path + " is not a glb");
  const uint32_t json_length = u32(b, 12);
  GltfParts parts;
  parts.json = nlohmann::json::parse(b.begin() + 20, b.begin() + 20 + json_length);
  const size_t bin_at = 20 + json_length;
  if (bin_at + 8 <= b.size()) {
    const uint32_t bin_length = u32(b, bin_at);
    parts.bin.assign(b.begin() + bin_at + 8, b.begin() + bin_at + 8 + bin_length);
    if (parts.json.contains("buffers")) parts.bin.resize(parts.json["buffers"][0]["byteLength"].get<size_t>());
  }
  return parts;
}

void GltfParts::write_glb(const std::string& path) const {
  nlohmann::json j = json;
  if (!bin.empty()) j["buffers"] = nlohmann::json::array({{{"byteLength", bin.size()}}});
  write_glb_json_text(path, j.dump(), bin);
}

void write_glb_json_text(const std::string& path, std::string text, const std::vector<uint8_t>& bin) {
  while (text.size() % 4) text += ' ';
  std::vector<uint8_t> padded = bin;
  while (padded.size() % 4) padded.push_back(0);
  std::vector<uint8_t> out = {'g', 'l', 'T', 'F'};
  put_u32(out, 2);
  put_u32(out, static_cast<uint32_t>(12 + 8 + text.size() + (padded.empty() ? 0 : 8 + padded.size())));
  put_u32(out, static_cast<uint32_t>(text.size()));
  put_u32(out, 0x4E4F534A);
  out.insert(out.end(), text.begin(), text.end());
  if (!padded.empty()) {
    put_u32(out, static_cast<uint32_t>(padded.size()));
    put_u32(out, 0x004E4942);
    out.insert(out.end(), padded.begin(), padded.end());
  }
  write_bytes(path, out);
}

void GltfParts::write_gltf_embedded(const std::string& path) const {
  nlohmann::json j = json;
  j["buffers"] = nlohmann::json::array(
      {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
  const std::string text = j.dump(1);
  write_bytes(path, std::vector<uint8_t>(text.begin(), text.end()));
}

void GltfParts::write_gltf_external(const std::string& path, const std::string& bin_name) const {
  nlohmann::json j = json;
  j["buffers"] = nlohmann::json::array({{{"byteLength", bin.size()}, {"uri", bin_name}}});
  const std::string text = j.dump(1);
  write_bytes(path, std::vector<uint8_t>(text.begin(), text.end()));
  write_bytes((std::filesystem::path(path).parent_path() / bin_name).string(), bin);
}

int GltfParts::add_float_accessor(const std::vector<float>& values, const std::string& type, bool with_bounds) {
  while (bin.size() % 4) bin.push_back(0);
  const size_t offset = bin.size();
  const auto* p = reinterpret_cast<const uint8_t*>(values.data());
  bin.insert(bin.end(), p, p + values.size() * sizeof(float));
  const int components = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
  json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(float)}});
  nlohmann::json accessor = {{"bufferView", json["bufferViews"].size() - 1},
                             {"componentType", 5126},
                             {"count", values.size() / components},
                             {"type", type}};
  if (with_bounds) {
    std::vector<float> lo(values.begin(), values.begin() + components), hi = lo;
    for (size_t i = 0; i < values.size(); ++i) {
      lo[i % components] = std::min(lo[i % components], values[i]);
      hi[i % components] = std::max(hi[i % components], values[i]);
    }
    accessor["min"] = lo;
    accessor["max"] = hi;
  }
  json["accessors"].push_back(accessor);
  return static_cast<int>(json["accessors"].size()) - 1;
}

std::vector<float> GltfParts::accessor_floats(int accessor) const {
  const auto& a = json["accessors"][accessor];
  const auto& view = json["bufferViews"][a["bufferView"].get<int>()];
  const std::string type = a["type"];
  const int components = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
  const size_t offset = view.value("byteOffset", size_t{0}) + a.value("byteOffset", size_t{0});
  std::vector<float> out(a["count"].get<size_t>() * components);
  std::memcpy(out.data(), bin.data() + offset, out.size() * sizeof(float));
  return out;
}

void GltfParts::set_accessor_floats(int accessor, const std::vector<float>& values) {
  const auto& a = json["accessors"][accessor];
  const auto& view = json["bufferViews"][a["bufferView"].get<int>()];
  const size_t offset = view.value("byteOffset", size_t{0}) + a.value("byteOffset", size_t{0});
  std::memcpy(bin.data() + offset, values.data(), values.size() * sizeof(float));
}

void GltfParts::premultiply_inverse_binds(int skin, const Mat4& left) {
  const int accessor = json["skins"][skin]["inverseBindMatrices"];
  std::vector<float> m = accessor_floats(accessor);
  for (size_t k = 0; k + 16 <= m.size(); k += 16) {
    Eigen::Map<Eigen::Matrix4f> ibm(m.data() + k);
    ibm = (left * ibm.cast<double>()).cast<float>();
  }
  set_accessor_floats(accessor, m);
}

int GltfParts::add_rotation_animation(const std::string& name, const std::vector<float>& times,
                                      const std::vector<std::pair<int, std::vector<float>>>& channels,
                                      const std::string& interpolation) {
  const int input = add_float_accessor(times, "SCALAR", /*with_bounds=*/true);
  nlohmann::json anim = {{"name", name}, {"samplers", nlohmann::json::array()}, {"channels", nlohmann::json::array()}};
  for (const auto& [node, rotations] : channels) {
    const int output = add_float_accessor(rotations, "VEC4");
    anim["samplers"].push_back({{"input", input}, {"output", output}, {"interpolation", interpolation}});
    anim["channels"].push_back({{"sampler", anim["samplers"].size() - 1}, {"target", {{"node", node}, {"path", "rotation"}}}});
  }
  if (!json.contains("animations")) json["animations"] = nlohmann::json::array();
  json["animations"].push_back(anim);
  return static_cast<int>(json["animations"].size()) - 1;
}

void GltfParts::scale_bone(const std::string& name, double factor) {
  const int n = node(name);
  auto& t = json["nodes"][n]["translation"];
  const Vec3 before(t[0].get<double>(), t[1].get<double>(), t[2].get<double>());
  for (int a = 0; a < 3; ++a) t[a] = before[a] * factor;
  int parent = -1;
  for (size_t i = 0; i < json["nodes"].size() && parent < 0; ++i)
    for (const auto& c : json["nodes"][i].value("children", nlohmann::json::array()))
      if (c.get<int>() == n) parent = static_cast<int>(i);
  const auto& skin = json["skins"][0];
  const std::vector<int> joints = skin["joints"].get<std::vector<int>>();
  std::vector<float> ibm = accessor_floats(skin["inverseBindMatrices"]);
  auto bind_of = [&](int node_index) -> Mat4 {
    for (size_t k = 0; k < joints.size(); ++k)
      if (joints[k] == node_index) return Eigen::Map<Eigen::Matrix4f>(ibm.data() + 16 * k).cast<double>().inverse();
    return Mat4::Identity();
  };
  // The bone's change in bind space: the parent's bind frame turns the node-local change.
  const Vec3 delta = bind_of(parent).topLeftCorner<3, 3>() * ((factor - 1.0) * before);
  std::vector<bool> below(json["nodes"].size(), false);
  below[n] = true;
  for (bool grew = true; grew;) {
    grew = false;
    for (size_t i = 0; i < json["nodes"].size(); ++i)
      if (below[i])
        for (const auto& c : json["nodes"][i].value("children", nlohmann::json::array()))
          if (!below[c.get<int>()]) below[c.get<int>()] = grew = true;
  }
  Mat4 shift = Mat4::Identity();
  shift.topRightCorner<3, 1>() = -delta;
  for (size_t k = 0; k < joints.size(); ++k) {
    if (!below[joints[k]]) continue;
    Eigen::Map<Eigen::Matrix4f> m(ibm.data() + 16 * k);
    m = (m.cast<double>() * shift).cast<float>();
  }
  set_accessor_floats(skin["inverseBindMatrices"], ibm);
}

int GltfParts::node(const std::string& name) const {
  const auto& nodes = json["nodes"];
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].value("name", "") == name) return static_cast<int>(i);
  return -1;
}

namespace {
// Every folder make_temp_dir made, removed when the test program ends: a test that forgets its
// folder (or stops at a failed assertion) must not leave it behind. Left behind, a day of suite
// runs had piled up 23,000 folders in /tmp, and every later write there read them all (the atomic
// writer looks in the target's folder for stale temporaries).
struct MadeFolders {
  std::mutex mutex;
  std::vector<std::filesystem::path> paths;
  const pid_t owner = ::getpid();  // a forked child that exits normally leaves its parent's folders alone
  ~MadeFolders() {
    if (std::getenv("UNTANGLE_KEEP_TEMP") || ::getpid() != owner) return;
    std::error_code ignored;
    for (const std::filesystem::path& p : paths) std::filesystem::remove_all(p, ignored);
  }
};
MadeFolders& made_folders() {
  static MadeFolders folders;
  return folders;
}
}  // namespace

std::string make_temp_dir(const std::string& tag) {
  MadeFolders& made = made_folders();
  const std::lock_guard<std::mutex> lock(made.mutex);
  static int counter = 0;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("untangle-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  made.paths.push_back(dir);
  return dir.string();
}

TempDir::~TempDir() {
  std::error_code ignored;
  if (std::getenv("UNTANGLE_KEEP_TEMP")) return;
  std::filesystem::remove_all(path, ignored);
}

std::string bench(const std::string& relative) { return std::string(UNTANGLE_BENCH_DIR) + "/" + relative; }

io::Character load_ok(const std::string& path) {
  auto c = io::load_character(path);
  EXPECT_TRUE(c.is_ok()) << c.status().message();
  if (!c.is_ok()) throw std::runtime_error(c.status().message());
  return std::move(c).value();
}

}  // namespace untangle::test

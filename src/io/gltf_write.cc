// save_pose and save_motion: a copy of the loaded document with new joint rotations (and an
// animation), its buffers packed, written atomically. Everything Untangle does not touch (mesh,
// materials, node extras, the file's own animations) is carried over from the copy.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <filesystem>
#include <ostream>
#include <streambuf>

#include "io/atomic_file.h"
#include "io/buffer_pack.h"
#include "io/character.h"
#include "io/document.h"
#include "io/node_transform.h"
#include "io/write_parts.h"
#include "io/written_json.h"
#include "rig/forward_kinematics.h"

namespace untangle::io {

StatusOr<Format> output_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".glb") return Format::kGlb;
  if (ext == ".gltf") return Format::kGltf;
  return invalid_input(path + ": unknown output format '" + ext + "' (write .glb or .gltf)");
}

Status check_character(const Character& ch, const std::string& out) {
  if (!ch.document) return invalid_input(out + ": the character has no glTF document to write into");
  const int nodes = static_cast<int>(ch.document->model.nodes.size());
  if (static_cast<int>(ch.joint_nodes.size()) != ch.skeleton.joint_count())
    return invalid_input(out + ": the character's joints do not match its document");
  for (const int n : ch.joint_nodes)
    if (n < 0 || n >= nodes) return invalid_input(out + ": the character's joints do not match its document");
  return Status::ok();
}

namespace {

Status check_pose(const Character& ch, const VecX& q, const std::string& out, const std::string& what) {
  if (q.size() != ch.skeleton.coordinate_count())
    return invalid_input(out + ": " + what + " has " + std::to_string(q.size()) + " coordinates, the skeleton of " +
                         ch.path + " has " + std::to_string(ch.skeleton.coordinate_count()));
  for (int k = 0; k < q.size(); ++k)
    if (!std::isfinite(q[k]))
      return invalid_input(out + ": " + what + " has a NaN or infinite coordinate (joint '" +
                           ch.skeleton.joint(k / 3).name + "')");
  return Status::ok();
}

std::vector<double> to_gltf(const Quat& q) { return {q.x(), q.y(), q.z(), q.w()}; }

// Joint nodes get the pose's rotations. A joint written as a matrix becomes TRS (rotation from q,
// translation and scale from the matrix): glTF allows no rotation beside a matrix.
Status set_joint_rotations(tinygltf::Model& m, const Character& ch, const VecX& q) {
  for (int j = 0; j < ch.skeleton.joint_count(); ++j) {
    const int n = ch.joint_nodes[j];
    tinygltf::Node& node = m.nodes[n];
    if (node.matrix.size() == 16) {
      auto trs = node_trs(m, n, ch.path);
      if (!trs.is_ok()) return trs.status();
      node.matrix.clear();
      node.translation = {trs->translation.x(), trs->translation.y(), trs->translation.z()};
      if (!trs->scale.isApprox(Vec3::Ones(), 1e-12)) node.scale = {trs->scale.x(), trs->scale.y(), trs->scale.z()};
    }
    node.rotation = to_gltf(rig::local_rotation(ch.skeleton.joint(j), q.segment<3>(3 * j)));
  }
  return Status::ok();
}

// Fitted capsules are written into the node extras, so the file says what the solver used and the
// next load reads them instead of fitting again. Other extras stay.
void write_fitted_capsules(tinygltf::Model& m, const Character& ch) {
  auto fitted = [](const std::vector<bool>& flags, int j) { return j < static_cast<int>(flags.size()) && flags[j]; };
  for (int j = 0; j < ch.skeleton.joint_count(); ++j) {
    if (!fitted(ch.radius_fitted, j) && !fitted(ch.tip_fitted, j)) continue;
    tinygltf::Value& extras = m.nodes[ch.joint_nodes[j]].extras;
    tinygltf::Value::Object object;
    if (extras.IsObject()) {
      for (const std::string& key : extras.Keys()) object[key] = extras.Get(key);
    } else if (extras.Type() != tinygltf::NULL_TYPE) {
      continue;  // extras that are not an object have no place for a capsule
    }
    const rig::Joint& joint = ch.skeleton.joint(j);
    if (fitted(ch.radius_fitted, j)) object["radius"] = tinygltf::Value(joint.radius);
    if (fitted(ch.tip_fitted, j)) {
      // The tip is in the node's own units (README.md), its radius in metres.
      const double scale = j < static_cast<int>(ch.node_scale.size()) ? ch.node_scale[j] : 1.0;
      tinygltf::Value::Array tip;
      for (int a = 0; a < 3; ++a) tip.push_back(tinygltf::Value(joint.tip[a] / scale));
      object["tip"] = tinygltf::Value(std::move(tip));
      object["tip_radius"] = tinygltf::Value(joint.tip_radius);
    }
    extras = tinygltf::Value(std::move(object));
  }
}

// An ostream target that appends to a string reserved up front. The serialised file holds the whole
// mesh buffer: an ostringstream would copy it at every regrowth and once more to hand it over.
class StringSink : public std::streambuf {
 public:
  explicit StringSink(std::string& out) : out_(out) {}

 protected:
  int_type overflow(int_type c) override {
    if (!traits_type::eq_int_type(c, traits_type::eof())) out_.push_back(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    out_.append(s, static_cast<size_t>(n));
    return n;
  }

 private:
  std::string& out_;
};

// What the JSON part of a written file may take beyond its buffers, reserved with them.
constexpr size_t kJsonReserve = 256 * 1024;

// Images whose URI is external are written back as they were; no image is ever re-encoded.
bool keep_image_as_is(const std::string*, const std::string*, const tinygltf::Image*, bool, std::string*, void*) {
  return false;
}

}  // namespace

StatusOr<tinygltf::Model> posed_copy(const Character& ch, const VecX& q, size_t room) {
  tinygltf::Model m = ch.document->model;
  if (Status s = set_joint_rotations(m, ch, q); !s.is_ok()) return s;
  write_fitted_capsules(m, ch);
  if (Status s = pack_buffers(m, ch.path, room); !s.is_ok()) return s;
  return m;
}

namespace {

// `wanted`, or the first of "wanted.1", "wanted.2", ... that no animation of `m` is called yet,
// so that players and tools that pick animations by name can tell the new one from the file's.
std::string unused_animation_name(const tinygltf::Model& m, const std::string& wanted) {
  auto taken = [&](const std::string& name) {
    return std::any_of(m.animations.begin(), m.animations.end(),
                       [&](const tinygltf::Animation& a) { return a.name == name; });
  };
  if (!taken(wanted)) return wanted;
  for (size_t k = 1;; ++k)
    if (const std::string name = wanted + "." + std::to_string(k); !taken(name)) return name;
}

}  // namespace

Status serialize_and_write(tinygltf::Model& m, Format format, const std::string& out, const std::string& source,
                           Durability durability) {
  if (Status s = fill_position_bounds(m, source); !s.is_ok()) return s;
  clear_bind_matrix_targets(m);
  tinygltf::TinyGLTF writer;
  writer.SetImageWriter(&keep_image_as_is, nullptr);
  std::string written;
  size_t buffer_bytes = 0;
  for (const tinygltf::Buffer& b : m.buffers) buffer_bytes += b.data.size();
  // A .gltf embeds its buffer as base64: four characters for three bytes.
  written.reserve((format == Format::kGltf ? buffer_bytes / 3 * 4 + 4 : buffer_bytes) + kJsonReserve);
  StringSink sink(written);
  std::ostream bytes(&sink);
  bool ok = false;
  try {
    ok = writer.WriteGltfSceneToStream(&m, bytes, /*prettyPrint=*/format == Format::kGltf,
                                       /*writeBinary=*/format == Format::kGlb);
  } catch (const std::exception& e) {
    return io_error(out + ": serialising glTF failed: " + e.what());
  }
  if (!ok || !bytes) return io_error(out + ": serialising glTF failed");
  if (Status s = restore_empty_objects(written, format == Format::kGlb, format == Format::kGltf, out); !s.is_ok())
    return s;
  return write_file_atomically(out, written, durability);
}

namespace {

// Hook for a moving root: rig::Motion keeps the root in place (self-collision does not depend on
// where the body stands), so there is no translation track yet. When motions carry one, return
// it here (one position per frame) and save_motion adds the channel.
std::vector<Vec3> root_translation_track(const Character& /*ch*/, const rig::Motion& /*motion*/) { return {}; }

}  // namespace

Status save_pose(const Character& character, const VecX& q, const std::string& path, Durability durability) {
  auto format = output_format(path);
  if (!format.is_ok()) return format.status();
  if (Status s = check_character(character, path); !s.is_ok()) return s;
  if (Status s = check_pose(character, q, path, "the pose"); !s.is_ok()) return s;
  auto m = posed_copy(character, q);
  if (!m.is_ok()) return m.status();
  return serialize_and_write(*m, *format, path, character.path, durability);
}

namespace {

// What save_motion refuses before it reads the motion's frames: a bad path, character, frame rate or
// frame. Returns the path's format.
StatusOr<Format> check_motion(const Character& character, const rig::Motion& motion, const std::string& path) {
  auto format = output_format(path);
  if (!format.is_ok()) return format.status();
  if (Status s = check_character(character, path); !s.is_ok()) return s;
  if (motion.frames.empty()) return invalid_input(path + ": the motion has no frames");
  if (!std::isfinite(motion.fps) || motion.fps <= 0.0)
    return invalid_input(path + ": the motion's frame rate must be a positive number");
  for (size_t k = 0; k < motion.frames.size(); ++k)
    if (Status s = check_pose(character, motion.frames[k], path, "frame " + std::to_string(k)); !s.is_ok()) return s;
  return format;
}

// save_motion once check_motion has passed.
Status write_checked_motion(const Character& character, const rig::Motion& motion, const rig::KeyedMotion& keys,
                            Format format, const std::string& animation_name, const std::string& path,
                            Durability durability) {
  bool keys_match = keys.rotation.size() == motion.frames.size() && keys.times.size() == motion.frames.size();
  for (const std::vector<Quat>& key : keys.rotation)
    keys_match = keys_match && static_cast<int>(key.size()) == character.skeleton.joint_count();
  if (!keys_match)
    return Status(StatusCode::kInternal, path + ": the motion's keys do not match its frames; nothing was written");

  const size_t frames = motion.frames.size();
  std::vector<float> times(frames);
  for (size_t k = 0; k < frames; ++k) {
    times[k] = static_cast<float>(static_cast<double>(k) / motion.fps);
    if (k > 0 && !(times[k] > times[k - 1]))
      return invalid_input(path + ": the motion is too long for its frame rate (key times collide in float)");
  }

  // The new views: key times, a rotation per joint and key, a root translation per key (each view
  // padded to 4 bytes).
  const size_t room = frames * sizeof(float) * (1 + 4 * character.skeleton.joint_count() + 3) +
                      4 * (character.skeleton.joint_count() + 2);
  auto copy = posed_copy(character, motion.frames[0], room);
  if (!copy.is_ok()) return copy.status();
  tinygltf::Model& m = *copy;
  const int time_accessor =
      append_float_accessor(m, append_view(m, times.data(), frames * sizeof(float)), TINYGLTF_TYPE_SCALAR, frames,
                            {times.front()}, {times.back()});
  tinygltf::Animation anim;
  anim.name = unused_animation_name(m, animation_name);
  append_rotation_channels(m, character, keys, time_accessor, anim);
  const std::vector<Vec3> root_track = root_translation_track(character, motion);
  if (root_track.size() == frames) {
    std::vector<float> t(3 * frames);
    for (size_t k = 0; k < frames; ++k)
      for (int c = 0; c < 3; ++c) t[3 * k + c] = static_cast<float>(root_track[k][c]);
    const int view = append_view(m, t.data(), t.size() * sizeof(float));
    add_channel(anim, time_accessor, append_float_accessor(m, view, TINYGLTF_TYPE_VEC3, frames, {}, {}), "LINEAR",
                character.joint_nodes[0], "translation");
  }
  m.animations.push_back(std::move(anim));
  return serialize_and_write(m, format, path, character.path, durability);
}

}  // namespace

Status save_motion(const Character& character, const rig::Motion& motion, const std::string& animation_name,
                   const std::string& path, Durability durability) {
  // The keys are made only from frames the check has passed (a frame of the wrong size would be
  // read past its end).
  const StatusOr<Format> format = check_motion(character, motion, path);
  if (!format.is_ok()) return format.status();
  return write_checked_motion(character, motion, rig::keyed_from_motion(character.skeleton, motion), *format,
                              animation_name, path, durability);
}

Status save_motion(const Character& character, const rig::Motion& motion, const rig::KeyedMotion& keys,
                   const std::string& animation_name, const std::string& path, Durability durability) {
  const StatusOr<Format> format = check_motion(character, motion, path);
  if (!format.is_ok()) return format.status();
  return write_checked_motion(character, motion, keys, *format, animation_name, path, durability);
}

}  // namespace untangle::io

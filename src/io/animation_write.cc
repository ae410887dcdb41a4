// Rotation channels for keyed motions, and save_animations: the file's own animations with their
// joint rotations replaced (a repaired clip), everything else about them kept.
#include <algorithm>
#include <set>

#include "io/buffer_pack.h"
#include "io/write_parts.h"

namespace untangle::io {

void add_channel(tinygltf::Animation& anim, int input, int output, const char* interpolation, int node,
                 const char* target) {
  tinygltf::AnimationSampler sampler;
  sampler.input = input;
  sampler.output = output;
  sampler.interpolation = interpolation;
  anim.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(anim.samplers.size()) - 1;
  channel.target_node = node;
  channel.target_path = target;
  anim.channels.push_back(channel);
}

void append_rotation_channels(tinygltf::Model& m, const Character& ch, const rig::KeyedMotion& keys,
                              int time_accessor, tinygltf::Animation& anim) {
  const size_t count = keys.times.size();
  const char* interpolation = keys.interpolation == rig::KeyInterpolation::kStep ? "STEP" : "LINEAR";
  std::vector<float> values(4 * count);
  for (int j = 0; j < ch.skeleton.joint_count(); ++j) {
    Quat previous = Quat::Identity();
    for (size_t k = 0; k < count; ++k) {
      Quat q = keys.rotation[k][j];
      // q and -q are one rotation, but players slerp between the stored numbers.
      if (k > 0 && previous.coeffs().dot(q.coeffs()) < 0.0) q.coeffs() *= -1.0;
      previous = q;
      values[4 * k] = static_cast<float>(q.x());
      values[4 * k + 1] = static_cast<float>(q.y());
      values[4 * k + 2] = static_cast<float>(q.z());
      values[4 * k + 3] = static_cast<float>(q.w());
    }
    const int view = append_view(m, values.data(), values.size() * sizeof(float));
    add_channel(anim, time_accessor, append_float_accessor(m, view, TINYGLTF_TYPE_VEC4, count, {}, {}), interpolation,
                ch.joint_nodes[j], "rotation");
  }
}

namespace {

// Drops the animation's rotation channels of skeleton joints and the samplers only they used,
// renumbering the channels that stay (translations, scales, other nodes). Returns the accessors the
// dropped samplers read (other samplers may read them too).
std::set<int> drop_joint_rotations(tinygltf::Animation& anim, const Character& ch) {
  const std::set<int> joints(ch.joint_nodes.begin(), ch.joint_nodes.end());
  std::vector<tinygltf::AnimationChannel> kept;
  for (const tinygltf::AnimationChannel& c : anim.channels)
    if (!(c.target_path == "rotation" && joints.count(c.target_node))) kept.push_back(c);
  std::vector<int> renumber(anim.samplers.size(), -1);
  std::vector<tinygltf::AnimationSampler> samplers;
  for (tinygltf::AnimationChannel& c : kept) {
    if (c.sampler < 0 || c.sampler >= static_cast<int>(anim.samplers.size())) continue;
    if (renumber[c.sampler] < 0) {
      renumber[c.sampler] = static_cast<int>(samplers.size());
      samplers.push_back(anim.samplers[c.sampler]);
    }
    c.sampler = renumber[c.sampler];
  }
  std::set<int> read;
  for (size_t i = 0; i < anim.samplers.size(); ++i)
    if (renumber[i] < 0) read.insert({anim.samplers[i].input, anim.samplers[i].output});
  anim.channels = std::move(kept);
  anim.samplers = std::move(samplers);
  return read;
}

// Every accessor index the document's core glTF 2.0 objects hold, by reference, so that one pass
// can read or renumber them all: primitives' attributes, indices and morph targets, skins' bind
// matrices, animation samplers.
template <typename Visit>
void for_each_accessor_reference(tinygltf::Model& m, Visit visit) {
  for (tinygltf::Mesh& mesh : m.meshes)
    for (tinygltf::Primitive& prim : mesh.primitives) {
      for (auto& [name, accessor] : prim.attributes) visit(accessor);
      visit(prim.indices);
      for (auto& target : prim.targets)
        for (auto& [name, accessor] : target) visit(accessor);
    }
  for (tinygltf::Skin& skin : m.skins) visit(skin.inverseBindMatrices);
  for (tinygltf::Animation& anim : m.animations)
    for (tinygltf::AnimationSampler& sampler : anim.samplers) {
      visit(sampler.input);
      visit(sampler.output);
    }
}

template <typename Visit>
void for_each_view_reference(tinygltf::Model& m, Visit visit) {
  for (tinygltf::Accessor& a : m.accessors) {
    visit(a.bufferView);
    if (a.sparse.isSparse) {
      visit(a.sparse.indices.bufferView);
      visit(a.sparse.values.bufferView);
    }
  }
  for (tinygltf::Image& image : m.images) visit(image.bufferView);
}

// Keeps the elements whose new index (renumber[i]) is not -1, in order.
template <typename T>
void keep_renumbered(std::vector<T>& items, const std::vector<int>& renumber) {
  std::vector<T> kept;
  for (size_t i = 0; i < items.size(); ++i)
    if (renumber[i] >= 0) kept.push_back(std::move(items[i]));
  items = std::move(kept);
}

// New indices for `count` objects with the `dropped` ones left out (-1 for those).
std::vector<int> renumbering(size_t count, const std::set<int>& dropped) {
  std::vector<int> renumber(count, -1);
  int next = 0;
  for (size_t i = 0; i < count; ++i)
    if (!dropped.count(static_cast<int>(i))) renumber[i] = next++;
  return renumber;
}

// Takes out of the document the accessors among `candidates` that nothing reads any more, then the
// buffer views only they read, and packs the buffer again without their bytes: a repaired clip
// carries no data of the keys it replaced (the validator's UNUSED_OBJECT). A document that uses
// any extension keeps them: extensions may refer to accessors and views in ways this cannot see.
Status drop_unread(tinygltf::Model& m, const std::set<int>& candidates, const std::string& path) {
  if (!m.extensionsUsed.empty() || candidates.empty()) return Status::ok();
  std::set<int> read;
  for_each_accessor_reference(m, [&](int& a) { read.insert(a); });
  std::set<int> dropped, views;
  for (int a : candidates)
    if (a >= 0 && a < static_cast<int>(m.accessors.size()) && !read.count(a)) {
      dropped.insert(a);
      views.insert(m.accessors[a].bufferView);
    }
  if (dropped.empty()) return Status::ok();
  const std::vector<int> accessors = renumbering(m.accessors.size(), dropped);
  keep_renumbered(m.accessors, accessors);
  for_each_accessor_reference(m, [&](int& a) {
    if (a >= 0 && a < static_cast<int>(accessors.size())) a = accessors[a];
  });
  for_each_view_reference(m, [&](int& v) { views.erase(v); });
  views.erase(-1);
  const std::vector<int> renumber = renumbering(m.bufferViews.size(), views);
  keep_renumbered(m.bufferViews, renumber);
  for_each_view_reference(m, [&](int& v) {
    if (v >= 0 && v < static_cast<int>(renumber.size())) v = renumber[v];
  });
  return pack_buffers(m, path);
}

}  // namespace

Status save_animations(const Character& character, const std::vector<NamedAnimation>& replacements,
                       const std::string& path, Durability durability) {
  auto format = output_format(path);
  if (!format.is_ok()) return format.status();
  if (Status s = check_character(character, path); !s.is_ok()) return s;
  auto copy = posed_copy(character, character.pose);
  if (!copy.is_ok()) return copy.status();
  tinygltf::Model& m = *copy;
  std::set<int> replaced;  // accessors the dropped samplers read, over all the clips
  for (const NamedAnimation& replacement : replacements) {
    const rig::KeyedMotion& keys = replacement.keys;
    auto found = std::find_if(m.animations.begin(), m.animations.end(),
                              [&](const tinygltf::Animation& a) { return a.name == replacement.name; });
    if (found == m.animations.end())
      return invalid_input(path + ": " + character.path + " has no animation '" + replacement.name + "' to replace");
    if (keys.times.empty() || keys.rotation.size() != keys.times.size())
      return invalid_input(path + ": the animation '" + replacement.name + "' has no keys");
    std::vector<float> times(keys.times.begin(), keys.times.end());
    for (size_t k = 1; k < times.size(); ++k)
      if (!(times[k] > times[k - 1]))
        return invalid_input(path + ": the key times of '" + replacement.name + "' collide in float");
    const int time_accessor =
        append_float_accessor(m, append_view(m, times.data(), times.size() * sizeof(float)), TINYGLTF_TYPE_SCALAR,
                              times.size(), {times.front()}, {times.back()});
    const std::set<int> dropped = drop_joint_rotations(*found, character);
    replaced.insert(dropped.begin(), dropped.end());
    append_rotation_channels(m, character, keys, time_accessor, *found);
  }
  // Once for all the clips: the buffer is packed again only once.
  if (Status s = drop_unread(m, replaced, path); !s.is_ok()) return s;
  return serialize_and_write(m, *format, path, character.path, durability);
}

}  // namespace untangle::io

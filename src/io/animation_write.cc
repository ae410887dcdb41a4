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
// renumbering the channels that stay (translations, scales, other nodes).
void drop_joint_rotations(tinygltf::Animation& anim, const Character& ch) {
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
  anim.channels = std::move(kept);
  anim.samplers = std::move(samplers);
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
    drop_joint_rotations(*found, character);
    append_rotation_channels(m, character, keys, time_accessor, *found);
  }
  return serialize_and_write(m, *format, path, character.path, durability);
}

}  // namespace untangle::io

// Animations: rotation channels of skeleton joints, resampled onto one time grid (the union of all
// key times of the animation) so that between two grid times every joint is a single slerp —
// what KeyedMotion promises the solver and the clearance checks.
#include <algorithm>
#include <set>

#include "io/accessor.h"
#include "io/read_parts.h"

namespace untangle::io {

namespace {

enum class Interp { kLinear, kStep, kCubic };

struct Channel {
  int joint = -1;
  Interp interp = Interp::kLinear;
  std::vector<double> times;
  std::vector<Quat> values;  // one per time (CUBICSPLINE: the value points only)
};

constexpr AccessorSpec kTimeSpec{{TINYGLTF_TYPE_SCALAR}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false};
constexpr AccessorSpec kRotationSpec{{TINYGLTF_TYPE_VEC4},
                                     {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
                                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                                     true};

// The channel's rotation at time t: held before the first and after the last key.
Quat evaluate(const Channel& c, double t) {
  if (t <= c.times.front()) return c.values.front();
  if (t >= c.times.back()) return c.values.back();
  const size_t i = static_cast<size_t>(std::upper_bound(c.times.begin(), c.times.end(), t) - c.times.begin()) - 1;
  if (c.interp == Interp::kStep || t == c.times[i]) return c.values[i];
  const double u = (t - c.times[i]) / (c.times[i + 1] - c.times[i]);
  return c.values[i].slerp(u, c.values[i + 1]).normalized();
}

StatusOr<Channel> read_channel(const tinygltf::Model& m, const tinygltf::AnimationSampler& sampler, int joint,
                               const std::string& path, const std::string& label) {
  Channel c;
  c.joint = joint;
  if (sampler.interpolation == "STEP") {
    c.interp = Interp::kStep;
  } else if (sampler.interpolation == "CUBICSPLINE") {
    c.interp = Interp::kCubic;
  } else if (!sampler.interpolation.empty() && sampler.interpolation != "LINEAR") {
    return file_error(path, label + ": unknown interpolation '" + sampler.interpolation + "'");
  }
  auto input = read_accessor(m, sampler.input, kTimeSpec, path, "key times of " + label);
  if (!input.is_ok()) return input.status();
  if (input->count == 0) return file_error(path, label + " has no keys");
  for (size_t k = 1; k < input->count; ++k)
    if (!(input->values[k] > input->values[k - 1]))
      return file_error(path, "accessor " + std::to_string(sampler.input) + " (key times of " + label +
                                  ") is not strictly increasing at key " + std::to_string(k));
  auto output = read_accessor(m, sampler.output, kRotationSpec, path, "rotations of " + label);
  if (!output.is_ok()) return output.status();
  const size_t per_key = c.interp == Interp::kCubic ? 3 : 1;  // in-tangent, value, out-tangent
  if (output->count != per_key * input->count)
    return file_error(path, "accessor " + std::to_string(sampler.output) + " (rotations of " + label + ") has " +
                                std::to_string(output->count) + " values for " + std::to_string(input->count) + " keys");
  c.times = input->values;
  for (size_t k = 0; k < input->count; ++k) {
    const double* v = output->values.data() + 4 * (per_key * k + (per_key == 3 ? 1 : 0));
    const Quat q(v[3], v[0], v[1], v[2]);  // glTF x, y, z, w
    if (q.norm() < 1e-6)
      return file_error(path, "accessor " + std::to_string(sampler.output) + " (rotations of " + label +
                                  ") has a zero quaternion at key " + std::to_string(k));
    c.values.push_back(q.normalized());
  }
  return c;
}

// Checked before a channel is read and as the key grid grows: the memory of the resampled motion
// is keys x joints, and verify's work grows with the keys.
Status too_many_keys(const std::string& path, size_t keys, int max_keys) {
  return file_error(path, "its animations have at least " + std::to_string(keys) + " key times, more than the " +
                              std::to_string(max_keys) + " Untangle takes (the key limit; --max-keys N raises it)");
}

}  // namespace

StatusOr<std::vector<NamedAnimation>> read_animations(const Document& doc, const SkeletonMap& map, int max_keys,
                                                      std::vector<std::string>* notes) {
  const tinygltf::Model& m = doc.model;
  const std::string& path = doc.path;
  std::vector<NamedAnimation> out;
  const int joint_count = static_cast<int>(map.joint_nodes.size());
  size_t keys_before = 0;  // key times of the animations already read
  for (int a = 0; a < static_cast<int>(m.animations.size()); ++a) {
    const tinygltf::Animation& anim = m.animations[a];
    const std::string name = anim.name.empty() ? "animation " + std::to_string(a) : anim.name;
    std::vector<Channel> channels;
    std::set<double> grid;  // the union of the channels' key times, grown channel by channel
    std::vector<int> first_channel(joint_count, -1);  // per joint, its rotation channel read
    bool other_paths = false, cubic = false;
    for (int ci = 0; ci < static_cast<int>(anim.channels.size()); ++ci) {
      const tinygltf::AnimationChannel& ch = anim.channels[ci];
      const std::string label = "animation '" + name + "' channel " + std::to_string(ci);
      if (ch.target_node < 0 || ch.target_node >= static_cast<int>(m.nodes.size()))
        return file_error(path, label + " targets node " + std::to_string(ch.target_node) + ", which does not exist");
      if (ch.sampler < 0 || ch.sampler >= static_cast<int>(anim.samplers.size()))
        return file_error(path, label + " uses sampler " + std::to_string(ch.sampler) + ", which does not exist");
      const int joint = map.node_to_joint[ch.target_node];
      if (joint < 0) continue;  // animates something that is not part of the skeleton
      if (ch.target_path != "rotation") {
        other_paths = true;
        continue;
      }
      // glTF allows one channel per node and property. Of two, a player may play either: a clip
      // checked on one could pass a limb through the body on the other.
      if (first_channel[joint] >= 0)
        return file_error(path, label + " animates the rotation of " + node_label(m, ch.target_node) + " as channel " +
                                    std::to_string(first_channel[joint]) +
                                    " does: glTF allows one channel per node and property, and a player may play "
                                    "either (keep one of them)");
      const int input = anim.samplers[ch.sampler].input;
      if (input >= 0 && input < static_cast<int>(m.accessors.size()) &&
          keys_before + m.accessors[input].count > static_cast<size_t>(max_keys))
        return too_many_keys(path, keys_before + m.accessors[input].count, max_keys);
      auto c = read_channel(m, anim.samplers[ch.sampler], joint, path, label + " (" + node_label(m, ch.target_node) + ")");
      if (!c.is_ok()) return c.status();
      cubic = cubic || c->interp == Interp::kCubic;
      first_channel[joint] = ci;
      grid.insert(c->times.begin(), c->times.end());
      if (keys_before + grid.size() > static_cast<size_t>(max_keys))
        return too_many_keys(path, keys_before + grid.size(), max_keys);
      channels.push_back(std::move(*c));
    }
    if (channels.empty()) {
      if (notes) notes->push_back("animation '" + name + "' has no rotation channel on a skeleton joint: skipped");
      continue;
    }
    keys_before += grid.size();
    bool all_step = true;
    for (const Channel& c : channels) all_step = all_step && c.interp == Interp::kStep;
    NamedAnimation named;
    named.name = name;
    rig::KeyedMotion& keys = named.keys;
    keys.interpolation = all_step ? rig::KeyInterpolation::kStep : rig::KeyInterpolation::kLinear;
    keys.times.assign(grid.begin(), grid.end());
    keys.rotation.assign(keys.times.size(), map.node_rotation);  // joints without a channel hold their node rotation
    for (size_t k = 0; k < keys.times.size(); ++k)
      for (const Channel& c : channels) keys.rotation[k][c.joint] = evaluate(c, keys.times[k]);
    if (notes) {
      if (cubic)
        notes->push_back("animation '" + name + "': CUBICSPLINE channels read as LINEAR between their value points");
      if (!all_step && std::any_of(channels.begin(), channels.end(), [](const Channel& c) { return c.interp == Interp::kStep; }))
        notes->push_back("animation '" + name + "': STEP channels mixed with LINEAR ones are slerped between grid times");
      if (other_paths) notes->push_back("animation '" + name + "': translation, scale and weight channels ignored");
    }
    out.push_back(std::move(named));
  }
  return out;
}

}  // namespace untangle::io

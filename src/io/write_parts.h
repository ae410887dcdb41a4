#pragma once
// PRIVATE to the io module. What the writers share (gltf_write.cc: poses and new motions;
// animation_write.cc: rotation channels and repaired animations): the output format, the posed copy
// of the loaded document, and the atomic serialisation.
#include <string>

#include "core/status.h"
#include "io/character.h"
#include "io/atomic_file.h"
#include "io/character_write.h"
#include "io/document.h"
#include "rig/motion.h"

namespace untangle::io {

enum class Format { kGlb, kGltf };

// .glb or .gltf from the path's extension; anything else is refused naming it.
StatusOr<Format> output_format(const std::string& path);

// The character can be written: it came from a file and its skeleton still maps onto it.
Status check_character(const Character& ch, const std::string& out);

// The copy of the document with the pose applied, buffers packed. The file's own animations stay
// as they were: they are the user's work, and packing moves views without renumbering them, so
// their accessors still point at the same keys.
// `room`: bytes the caller will append to the packed buffer (pack_buffers).
StatusOr<tinygltf::Model> posed_copy(const Character& ch, const VecX& q, size_t room = 0);

// Position bounds filled, the model serialised and written to `out` atomically.
Status serialize_and_write(tinygltf::Model& m, Format format, const std::string& out, const std::string& source,
                           Durability durability);

// One sampler (input: key times, output: values) and the channel that drives `node`'s `target`.
void add_channel(tinygltf::Animation& anim, int input, int output, const char* interpolation, int node,
                 const char* target);

// A rotation channel per skeleton joint for `keys` (LINEAR or STEP as they say), on the key-time
// accessor `time_accessor`; each key's quaternion on the side of its predecessor's, so that every
// interval slerps the short way.
void append_rotation_channels(tinygltf::Model& m, const Character& ch, const rig::KeyedMotion& keys,
                              int time_accessor, tinygltf::Animation& anim);

// The glTF of a generated character (character_write.cc) before it is serialised, for writers that
// add to it (bvh_import.cc adds the take). Joint j of the model is node *first_joint_node + j.
Status build_character_gltf(const mesh::CharacterModel& model, const std::string& path, const WriteStyle& style,
                            tinygltf::Model& m, int* first_joint_node);

}  // namespace untangle::io

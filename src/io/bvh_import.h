#pragma once
// A motion-capture take as a character: the BVH skeleton in metres (rest rotations identity, as
// BVH's rest pose is the zero of every channel), capsules on its bones sized by human proportions
// (or copied by joint name from a character of the same skeleton), a plain capsule skin, and the
// take as one LINEAR animation — each joint's rotation at every frame, the root's translation as
// the take moves it.
#include <string>
#include <vector>

#include "core/status.h"
#include "io/bvh_read.h"
#include "io/character.h"
#include "mesh/character_model.h"
#include "rig/motion.h"

namespace untangle::io {

struct BvhImportOptions {
  double scale = 0.0;          // metres per file unit; 0: chosen from the skeleton's height
  double radius_scale = 1.0;   // every capsule radius multiplied by this
  const Character* like = nullptr;  // radii copied from its joints of the same names
};

struct BvhImport {
  mesh::CharacterModel model;          // joints (metres, radii, tips at the End Sites) and the capsule skin
  rig::KeyedMotion keys;               // per frame f at f * frame time: every joint's local rotation
  std::vector<Vec3> root_translation;  // per frame, metres
  double scale = 1.0;                  // metres per file unit used
  std::string unit;                    // what the scale was taken to be ("centimetres", "given by --scale", ...)
  double height = 0.0;                 // rest height, metres
  int radii_from_like = 0;             // capsules whose radius came from `like`
  std::vector<std::string> notes;      // what the import left out or assumed
};

// A human body is this tall (metres) in any unit the scale detection accepts.
constexpr double kMinHumanHeight = 1.2;
constexpr double kMaxHumanHeight = 2.2;
// The height a skeleton in no known unit is scaled to.
constexpr double kTypicalHumanHeight = 1.7;

StatusOr<BvhImport> import_bvh(const BvhTake& take, const BvhImportOptions& options);

// Writes the character with the take as its animation `animation_name`, atomically.
Status save_bvh_import(const BvhImport& imported, const std::string& animation_name, const std::string& path,
                       Durability durability = Durability::kFlushed);

// Whether the path ends in .bvh (any case): load_character hands such files to load_bvh_character.
bool has_bvh_extension(const std::string& path);

// What the editor opens for a .bvh: the take imported with the defaults, written to a temporary
// file, loaded as any character (then the temporary file is removed). Errors name `path`.
StatusOr<Character> load_bvh_character(const std::string& path, const std::vector<LimitOverride>& limits,
                                       const LoadLimits& bounds = {}, const LoadParts& parts = {});

}  // namespace untangle::io

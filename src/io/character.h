#pragma once
// glTF in and out. A character file becomes a format-neutral Character (skeleton, pose, skin,
// animations); writing puts a pose or a motion back into a copy of the file it came from, so
// mesh, skin, materials, node extras and the file's own animations survive.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/types.h"
#include "io/atomic_file.h"
#include "rig/motion.h"
#include "rig/skeleton.h"
#include "rig/skin.h"

namespace untangle::io {

// The loaded glTF document, kept opaque so that no header outside io sees tinygltf.
class Document;

struct NamedAnimation {
  std::string name;
  rig::KeyedMotion keys;
};

struct Character {
  std::string path;                    // the file it came from, for messages
  rig::Skeleton skeleton;              // radii filled (from extras or fitted from the skin)
  VecX pose;                           // q of the file's node rotations (skeleton.h)
  rig::SkinMesh skin;                  // every skinned primitive of the character's skins, rest pose (q = 0), world;
                                       // empty when the load asked for no skin (LoadParts) and fitted none
  std::vector<NamedAnimation> animations;
  std::vector<std::string> notes;      // what the loader folded, fitted, merged or skipped
  std::vector<int> joint_nodes;        // glTF node index of each skeleton joint
  std::vector<bool> radius_fitted;     // per joint: radius fitted from the skin (not from extras)
  std::vector<bool> tip_fitted;        // per joint: tip capsule fitted from the skin
  std::vector<double> node_scale;      // per joint: metres per unit of the joint node's own frame at rest
  std::vector<std::string> limit_report;  // per joint, when human limits were applied: which and why
  std::shared_ptr<const Document> document;
};

// Joint limits given outside the file (untangle-cli --limits), in the convention of
// extras.limits_deg: radians of rest · Rz · Ry · Rx. They win over the file's and the human ones.
struct LimitOverride {
  std::string joint;
  std::array<rig::AngleRange, 3> limits;
};

// Reads a limits file: one JSON object whose keys are joint names and whose values are
// [[xlo, xhi], [ylo, yhi], [zlo, zhi]] in degrees. Errors name the file and the entry.
StatusOr<std::vector<LimitOverride>> read_limits_file(const std::string& path);

// Bounds on what a file may ask of Untangle, checked before the work that grows with them (the
// solver's cost grows with the square of the joints; the animations' memory with keys x joints).
// untangle-cli raises them with --max-joints and --max-keys, which the messages name.
struct LoadLimits {
  static constexpr int kDefaultMaxJoints = 1000;   // a rig with every finger and face bone has a few hundred
  static constexpr int kDefaultMaxKeys = 20000;    // over all animations: 11 minutes at 30 keys a second
  int max_joints = kDefaultMaxJoints;  // distinct joints of the character's skins
  int max_keys = kDefaultMaxKeys;      // animation key times of the file, each animation's union counted
};

// What a caller needs of the skin beyond the capsules. Placing it in the rest pose and welding it
// is nearly half of a load's time (0.65 of the 1.4 ms a 2,000-vertex benchmark pose takes), and
// the solving commands only pose capsules. Either way the skin is read and checked (its weights
// decide the skeleton), so a file is refused or taken alike.
struct LoadParts {
  // Character::skin filled (the editor draws it, info measures its coverage, export-vtk writes
  // it). Off, it is filled only when capsules are fitted from it, and is otherwise empty.
  bool skin = true;
};
// What the solving commands and the benchmarks load: no skin mesh unless capsules are fitted from it.
inline constexpr LoadParts kCapsulesOnly{false};

// Reads a .glb or .gltf (embedded or external buffers). Errors name the file and the problem.
// `limits` (optional) override the named joints' limits; a name the skeleton lacks is an error.
// A file past `bounds` is refused with a sentence naming the bound, the count found and the flag.
StatusOr<Character> load_character(const std::string& path, const std::vector<LimitOverride>& limits = {},
                                   const LoadLimits& bounds = {}, const LoadParts& parts = {});

// Two files hold one character when each bone's length (Joint::offset norm) and capsule radius
// (Joint::radius) agree within the larger of these. Exporters round (single precision, a few
// decimals in a text .gltf, a centimetre rig's 0.01 scale multiplied in), so exact equality would
// refuse files of one character; a different character is off by far more. Within the tolerance
// the solver judges both poses on the reference's capsules.
constexpr double kSameCharacterAbsoluteTolerance = 0.001;  // metres
constexpr double kSameCharacterRelativeTolerance = 0.01;   // of the larger of the two values

// Ok when `other` is the same character as `reference`: the same joints (matched by name, or by
// their order in the skin when either file leaves a joint unnamed or repeats a name), the same
// parents, and every bone's length and capsule radius equal within the tolerances above (a bone
// without a capsule in one file has none in the other). Otherwise the first difference, as
// "B.glb is not the same character as A.glb: bone 'LeftForeArm' is 0.262 m long in A.glb and
// 0.301 m in B.glb" (`other` is the file named as differing).
Status check_same_character(const Character& reference, const Character& other);

// The pose of `source` expressed on `target`'s skeleton, joints paired as check_same_character
// pairs them. Fails with check_same_character's message when `source` is not the same character.
StatusOr<VecX> match_pose(const Character& target, const Character& source);

// Writes the character in pose q (the joint nodes' rotations). The file's own animations are kept
// as they were, keys and names unchanged. Atomic: nothing is written on failure and an existing
// file is replaced by rename.
Status save_pose(const Character& character, const VecX& q, const std::string& path,
                 Durability durability = Durability::kFlushed);

// Writes the character (posed at the motion's first frame) with the file's own animations kept as
// save_pose keeps them, plus one new LINEAR animation with a rotation channel per joint (and a
// translation channel for the root if it moves), one key per frame at motion.fps. The new
// animation is called `animation_name`, or "NAME.1", "NAME.2", ... (the first one free) when the
// file already has an animation of that name. Atomic like save_pose.
Status save_motion(const Character& character, const rig::Motion& motion,
                   const std::string& animation_name, const std::string& path,
                   Durability durability = Durability::kFlushed);
// The same with the motion's keys already made (rig::keyed_from_motion of `motion`, one per frame),
// for callers that checked them: they are written as they are.
Status save_motion(const Character& character, const rig::Motion& motion, const rig::KeyedMotion& keys,
                   const std::string& animation_name, const std::string& path,
                   Durability durability = Durability::kFlushed);

// Writes the character (in its file's pose) with the joint rotations of each named animation of
// the file replaced by `replacements[i].keys` (LINEAR or STEP at its key times): a repaired clip
// under its own name. Other channels (root translation, scale, other nodes) and other animations
// stay as they were. Atomic like save_pose.
Status save_animations(const Character& character, const std::vector<NamedAnimation>& replacements,
                       const std::string& path, Durability durability = Durability::kFlushed);

}  // namespace untangle::io

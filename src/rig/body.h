#pragma once
// The body the solver sees: one capsule per bone segment (from a joint's origin to a child's
// origin, carried rigidly by that joint's frame), one more beyond each leaf that has a tip (head,
// hand, foot: Joint::tip), and the segment pairs that repel each other.
//
// Pairs: every pair of segments except those sharing a joint, those whose capsules overlap or
// nearly touch in the rest pose (kRestNearMiss, the convention of ../shared/bench/README.md), and
// pairs inside one hand or foot (finger against finger: see kExtremityFraction).
#include <array>
#include <string>
#include <vector>

#include "core/types.h"
#include "rig/forward_kinematics.h"
#include "rig/skeleton.h"

namespace untangle::rig {

struct Segment {
  int joint = -1;  // the joint whose frame carries the capsule
  int child = -1;  // the child joint where the axis ends; -1 for a leaf's tip capsule
  double radius = 0.0;
  std::string name;
  // The axis runs from the carrying joint's origin to `end`, in that joint's frame (metres): the
  // child's offset, or the tip.
  Vec3 end = Vec3::Zero();
};

// World ends of a segment's axis.
// (Bone segments end at their child, whose position FK already has.)
inline Vec3 segment_start(const JointFrames& frames, const Segment& s) { return frames.position[s.joint]; }
inline Vec3 segment_end(const JointFrames& frames, const Segment& s) {
  if (s.child >= 0) return frames.position[s.child];
  return frames.position[s.joint] + frames.rotation[s.joint] * s.end;
}

struct SegmentPair {
  int a = -1, b = -1;  // indices into Body::segments
};

// Why a bone got no capsule.
struct SkippedBone {
  std::string name;
  std::string reason;
};

struct Body {
  std::vector<Segment> segments;
  std::vector<SegmentPair> pairs;
  std::vector<SkippedBone> skipped;
  int rest_overlap_pairs = 0;  // pairs left out because they overlap or nearly touch at rest
  int extremity_pairs = 0;     // pairs left out because both lie inside one hand or foot
};

// Segments shorter than this fraction of the skeleton's rest height are skipped (finger and toe
// tips): their capsules would be thinner than the joints around them and dominate the energy.
constexpr double kMinSegmentFraction = 0.02;

// Pairs closer than this at rest (metres, clearance) are one body, not two limbs: the
// next-but-one spine segments of many real rigs sit millimetres apart by construction and would
// make the rest pose's energy explode without ever being able to separate.
constexpr double kRestNearMiss = 0.002;

// Pairs whose two segments both lie inside a subtree reaching less than this fraction of the rest
// height (a hand with its fingers, a foot with its toes) are left out.
constexpr double kExtremityFraction = 0.15;

// The one name of a capsule, in info, notes and messages: "Parent->Child" for a bone segment,
// "Joint tip" for a leaf's tip capsule (child -1).
std::string segment_name(const Skeleton& skeleton, int joint, int child);

// Largest extent of the rest pose's joints along any world axis (metres): the body's height.
double rest_height(const Skeleton& skeleton);

// Builds segments from the joints' radii (Joint::radius of each child joint, which must be >= 0
// for every segment kept; Joint::tip_radius for tips) and the pair list.
Body build_body(const Skeleton& skeleton);

// Clearance of one pair: distance between the capsule axes minus both radii (metres).
double pair_clearance(const Body& body, const JointFrames& frames, const SegmentPair& pair);

}  // namespace untangle::rig

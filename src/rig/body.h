#pragma once
// The body the solver sees: one capsule per bone segment (from a joint's origin to a child's
// origin, carried rigidly by that joint's frame) and the segment pairs that repel each other.
//
// Pairs: every pair of segments except those sharing a joint and those whose capsules already
// overlap in the rest pose (the convention of ../shared/bench/README.md), and pairs inside one hand
// or foot (finger against finger: see kExtremityFraction).
#include <array>
#include <string>
#include <vector>

#include "core/types.h"
#include "rig/forward_kinematics.h"
#include "rig/skeleton.h"

namespace untangle::rig {

struct Segment {
  int joint = -1;  // the joint whose frame carries the capsule (the axis starts at its origin)
  int child = -1;  // the child joint where the axis ends
  double radius = 0.0;
  std::string name;
};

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
  int rest_overlap_pairs = 0;  // pairs left out because they overlap at rest
  int extremity_pairs = 0;     // pairs left out because both lie inside one hand or foot
};

// Segments shorter than this fraction of the skeleton's rest height are skipped (finger and toe
// tips): their capsules would be thinner than the joints around them and dominate the energy.
constexpr double kMinSegmentFraction = 0.02;

// Pairs whose two segments both lie inside a subtree reaching less than this fraction of the rest
// height (a hand with its fingers, a foot with its toes) are left out.
constexpr double kExtremityFraction = 0.15;

// Builds segments from the joints' radii (Joint::radius of each child joint, which must be >= 0
// for every segment kept) and the pair list.
Body build_body(const Skeleton& skeleton);

// Clearance of one pair: distance between the capsule axes minus both radii (metres).
double pair_clearance(const Body& body, const JointFrames& frames, const SegmentPair& pair);

}  // namespace untangle::rig

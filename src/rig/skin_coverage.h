#pragma once
// How well the capsules the solver sees follow the character's skin: a capsule model that misses
// limbs gives wrong answers ("intersection-free" for a hand inside the chest), one that bulges far
// past the mesh flags motions whose skin stays clear.
#include "rig/body.h"
#include "rig/skin.h"

namespace untangle::rig {

// A vertex farther than this outside every capsule (metres) counts as uncovered.
constexpr double kCoverageSlack = 0.04;

struct SkinCoverage {
  int vertices = 0;              // weighted skin vertices measured
  double outside_fraction = 0.0; // of them, the fraction more than kCoverageSlack outside every capsule
  double median_distance = 0.0;  // median distance of a vertex from the nearest capsule surface (metres)
};

// Measured in the rest pose, where the skin's positions are given. Unweighted vertices (no joint
// moves them) are not measured.
SkinCoverage skin_coverage(const Skeleton& skeleton, const Body& body, const SkinMesh& skin);

}  // namespace untangle::rig

#pragma once
// Larger characters for the scaling table, built from the benchmark rig's skeleton: finger chains on
// each hand (a 65-joint character like a real export), and copies side by side under one root
// ("characters in contact": one skeleton, so every pair between them repels too).
#include <vector>

#include "core/types.h"
#include "rig/skeleton.h"

namespace untangle::bench {

// The skeleton with five three-phalanx fingers on each joint named *Hand, a toe on each *ToeEnd
// and a crown above HeadEnd (65 joints for the 22-joint benchmark rig). New joints come after the
// old ones, so a pose of the old skeleton extends by zeros (fingers straight, as at rest).
rig::Skeleton with_fingers(const rig::Skeleton& skeleton);

// The characters under a new fixed root, the i-th shifted by i * spacing along the root frame's z
// (one behind the other). A pose of the whole is 3 zeros, then one pose per character.
rig::Skeleton side_by_side(const std::vector<const rig::Skeleton*>& characters, double spacing);

// q of the old skeleton padded with zeros to `skeleton` (with_fingers), or repeated per copy.
VecX padded_pose(const VecX& q, const rig::Skeleton& skeleton);
VecX repeated_pose(const std::vector<VecX>& per_copy);

}  // namespace untangle::bench

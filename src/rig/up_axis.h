#pragma once
// Which way is up for a character. glTF is y up, but a character read from a motion-capture take
// stands the way its tool wrote it (some write z up), so what depends on the ground (planted
// feet) asks the skeleton instead of assuming y.
#include "core/types.h"
#include "rig/skeleton.h"

namespace untangle::rig {

// The world axis (+-x, +-y or +-z, unit length) the character's rest pose stands along: from the
// first joint with more than one child (the pelvis, below any single-child root chain) toward the
// centre of its largest child subtree — the trunk, which carries the head and arms, where the
// others are legs. A skeleton with no such branching reads as y up.
Vec3 up_axis(const Skeleton& skeleton);

}  // namespace untangle::rig

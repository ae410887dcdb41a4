#pragma once
// A plain skin for characters that come without one (a motion-capture skeleton): every capsule of
// the joints (segment parent -> child of the child's radius, carried by the parent; a joint's tip
// capsule, carried by the joint) as its own closed triangle shell, each vertex weighted wholly to
// the joint that carries it. Enough to see and export the body; the capsules stay what the solver
// uses (the file states them as extras).
#include <vector>

#include "mesh/character_model.h"
#include "rig/skeleton.h"

namespace untangle::mesh {

// Segments shorter than this (metres) get no shell: a zero-length bone has no direction.
constexpr double kMinShellLength = 1e-6;

// Fills model.skin and model.normals from model.joints (rest pose, radii and tips as set).
void add_capsule_skin(CharacterModel& model, int sides = 12, int rings = 4);

}  // namespace untangle::mesh

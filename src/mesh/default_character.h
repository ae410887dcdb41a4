#pragma once
// The default character, generated: humanoid skeleton -> VTK body surface of its capsules ->
// OpenMesh skinning. Deterministic (no randomness, no threads that change results).
#include <string>
#include <vector>

#include "mesh/body_surface.h"
#include "mesh/character_model.h"
#include "mesh/skin_weights.h"

namespace untangle::mesh {

struct DefaultCharacterReport {
  int contour_triangles = 0;
  SkinningReport skinning;
};

struct CharacterShape {
  bool fingers = false;  // the 65-joint Mixamo layout with skinned fingers (humanoid_joints_with_fingers)
};

CharacterModel make_default_character(DefaultCharacterReport* report = nullptr, const CharacterShape& shape = {});

// The capsules of a joint list at rest (segment parent(c) -> c, radius of c).
std::vector<Capsule> rest_capsules(const std::vector<rig::Joint>& joints);

}  // namespace untangle::mesh

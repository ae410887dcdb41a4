#pragma once
// A character as the generators build it, before it becomes a glTF file: the joints (topological
// order, root first, rest rotations identity in the default character), a skinned surface in the
// bind pose and its vertex normals. io::save_character_model writes it; io::load_character reads
// the result back as any other file.
#include <string>
#include <vector>

#include "core/types.h"
#include "rig/skeleton.h"
#include "rig/skin.h"

namespace untangle::mesh {

struct CharacterModel {
  std::string name = "Character";
  std::vector<rig::Joint> joints;   // parent before child; offsets in metres, world frame = root frame
  rig::SkinMesh skin;               // bind pose (= rest pose), world space; joint indices into `joints`
  std::vector<Vec3> normals;        // #vertices, unit
  Vec4 base_color = Vec4(0.72, 0.62, 0.55, 1.0);
};

// World position of every joint of `joints` at rest (rest rotations applied, no root frame).
std::vector<Vec3> rest_positions(const std::vector<rig::Joint>& joints);

}  // namespace untangle::mesh

#include "mesh/default_character.h"

#include "mesh/humanoid.h"

namespace untangle::mesh {

std::vector<Capsule> rest_capsules(const std::vector<rig::Joint>& joints) {
  const std::vector<Vec3> p = rest_positions(joints);
  std::vector<Capsule> capsules;
  for (size_t c = 1; c < joints.size(); ++c)
    if (joints[c].radius >= 0.0) capsules.push_back({p[joints[c].parent], p[c], joints[c].radius});
  return capsules;
}

CharacterModel make_default_character(DefaultCharacterReport* report, const CharacterShape& shape) {
  CharacterModel model;
  model.name = shape.fingers ? "Untangle with fingers" : "Untangle";
  model.joints = shape.fingers ? humanoid_joints_with_fingers() : humanoid_joints();
  const SurfaceMesh surface = capsule_surface(rest_capsules(model.joints));
  const SkinningReport skinning = skin_surface(surface, model);
  if (report) {
    report->contour_triangles = surface.contour_triangles;
    report->skinning = skinning;
  }
  return model;
}

}  // namespace untangle::mesh

#pragma once
// The surface as a skinned mesh, done with OpenMesh (kept inside skin_weights.cc): cleanup
// (degenerate and non-manifold faces, isolated vertices), vertex normals, and skin weights that
// fall off smoothly with the distance from each bone's capsule, diffused over the mesh so that
// weights blend across joints, at most four influences per vertex, summing to 1.
#include <string>
#include <vector>

#include "mesh/body_surface.h"
#include "mesh/character_model.h"
#include "rig/skeleton.h"

namespace untangle::mesh {

struct SkinningOptions {
  double falloff = 0.025;   // metres beyond the nearest capsule at which a bone's weight is 1/e
  int diffusion_rounds = 4;  // neighbour averaging over the mesh, to blend at the joints
};

struct SkinningReport {
  int dropped_faces = 0;     // degenerate or non-manifold
  int removed_vertices = 0;  // isolated after the drop
};

// Fills model.skin and model.normals from `surface` for model.joints (whose radii give the bones'
// capsules: the segment parent(c) -> c is carried by parent(c)).
SkinningReport skin_surface(const SurfaceMesh& surface, CharacterModel& model, const SkinningOptions& options = {});

}  // namespace untangle::mesh

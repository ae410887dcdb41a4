#pragma once
// One vertex where an exporter wrote several: glTF has one index per vertex for every attribute,
// so Blender splits a vertex at every UV seam and hard edge, and a character split over several
// meshes (Ready Player Me's body, outfit and head) repeats the vertices along each cut. The copies
// sit at the same position with the same weights; counted once each, they make a capsule's fit
// (its vertex counts and quantiles) and the skin's statistics depend on how the file was cut.
#include "rig/skin.h"

namespace untangle::mesh {

// Merges vertices with bit-identical bind positions and identical influences (the same joints
// with the same weights, in any order) into the first of them, and points every triangle at the
// merged vertices; triangles that lose a corner to the merge, or that name a vertex the skin does
// not have, are dropped. Copies that differ by float rounding stay apart: exporters write the
// copies of one vertex from the same floats. Vertices at no finite position are left as they are.
// Returns how many vertices were merged away.
int weld_coincident_vertices(rig::SkinMesh& skin);

}  // namespace untangle::mesh

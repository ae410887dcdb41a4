#pragma once
// Motions out for analysis in ParaView: triangle surfaces written as VTK XML polydata (.vtp), with
// the frame's energy and clearance as field data, and the .pvd time series that lists them.
#include <array>
#include <string>
#include <vector>

#include "core/status.h"
#include "core/types.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"

namespace untangle::mesh {

struct TriangleSurface {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
};

// Every capsule of the body at the given frames, as closed triangle meshes (`sides` around,
// `rings` per hemisphere).
TriangleSurface capsule_surface(const rig::Body& body, const rig::JointFrames& frames, int sides = 16, int rings = 4);

struct FrameFields {
  double time = 0.0;
  double energy = 0.0;
  double min_clearance = 0.0;
};

// Writes one .vtp (binary, zlib-compressed). Fails naming the file.
Status write_vtp(const std::string& path, const TriangleSurface& surface, const FrameFields& fields);

struct SeriesEntry {
  double time = 0.0;
  int part = 0;          // 0 capsules, 1 skinned surface
  std::string file;      // relative to the .pvd
};

// Reads a .vtp back (for tests and tools): its triangles and field data.
StatusOr<std::pair<TriangleSurface, FrameFields>> read_vtp(const std::string& path);

// Writes the ParaView collection file (atomically).
Status write_pvd(const std::string& path, const std::vector<SeriesEntry>& entries);

}  // namespace untangle::mesh

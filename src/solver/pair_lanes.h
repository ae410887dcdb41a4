#pragma once
// The exact energy's per-pair geometry (rig::closest_parameters, the axes' distance, the first
// axis' closest point) four pairs at a time, on AVX2 where the processor has it (asked at run
// time: the build stays plain x86-64). The lanes do the scalar kernel's operations in its order,
// without fused multiply-adds, so every result is the scalar kernel's to the bit
// (pair_lanes_test.cc): paths do not depend on the machine.
// Plain arrays in and out, and no Eigen in the AVX2 code: Eigen's types take their layout and
// alignment from the flags a unit is built with, so AVX2 code must not share them with the rest.
namespace untangle::solver::lanes {

// Per segment: its axis start (x, y, z), its axis (ax, ay, az) and the axis' squared length.
struct SegmentArrays {
  const double *x, *y, *z, *ax, *ay, *az, *length2;
};
// Per pair: its two segments and their radii.
struct PairArrays {
  const int *a, *b;
  const double *radius_a, *radius_b;
};
// Per listed pair k: clearance; the first axis' closest point (ox, oy, oz: start + s axis, which
// the gradient's moment is taken at); separation (x, y, z) from the second axis' closest point to
// the first's; and the axes' distance.
struct GeometryOut {
  double *clearance, *ox, *oy, *oz, *sx, *sy, *sz, *distance;
};

// Whether pair_geometry runs four lanes at once here.
bool available();
// Fills out[k] for k < count with the geometry of pair list[k] (of pair k when list is null).
// Batches with a point-like segment, and the last count % 4 pairs, take the scalar kernel.
void pair_geometry(const SegmentArrays& segments, const PairArrays& pairs, const int* list, int count,
                   const GeometryOut& out);

}  // namespace untangle::solver::lanes

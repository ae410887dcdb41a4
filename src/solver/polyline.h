#pragma once
// Polylines in joint space, the smoothing's geometry: length, turning angles and even resampling.
// No clearances here: certifying what these make is smooth.cc's work.
#include <vector>

#include "core/types.h"

namespace untangle::solver {

double polyline_length(const std::vector<VecX>& path);

// Turning angle at v between the steps prev -> v and v -> next (degrees; 0 when a step is empty).
double turn_deg(const VecX& prev, const VecX& v, const VecX& next);

// Poses spaced evenly by arc length along the polyline, first and last kept exactly; count >= 2.
std::vector<VecX> resample_path(const std::vector<VecX>& path, int count);

// As resample_path; pieces[i] = index of the path vertex that ends the piece holding sample i.
std::vector<VecX> resample_along(const std::vector<VecX>& path, int count, std::vector<int>* pieces);

// Number of frames that cover `path` at `spacing` radians per frame (at least 2).
int frames_for_spacing(const std::vector<VecX>& path, double spacing);

}  // namespace untangle::solver

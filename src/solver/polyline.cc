#include "solver/polyline.h"

#include <algorithm>
#include <cmath>

namespace untangle::solver {

double polyline_length(const std::vector<VecX>& path) {
  double length = 0.0;
  for (size_t k = 1; k < path.size(); ++k) length += (path[k] - path[k - 1]).norm();
  return length;
}

double turn_deg(const VecX& prev, const VecX& v, const VecX& next) {
  // One pass, no temporaries: relaxation asks this of every frame at every sweep.
  double aa = 0.0, bb = 0.0, ab = 0.0;
  for (Eigen::Index k = 0; k < v.size(); ++k) {
    const double a = v[k] - prev[k], b = next[k] - v[k];
    aa += a * a;
    bb += b * b;
    ab += a * b;
  }
  if (aa <= 0.0 || bb <= 0.0) return 0.0;
  return std::acos(std::clamp(ab / std::sqrt(aa * bb), -1.0, 1.0)) / kDegToRad;
}

std::vector<VecX> resample_along(const std::vector<VecX>& path, int count, std::vector<int>* pieces) {
  if (path.empty()) return {};
  const double total = polyline_length(path);
  if (path.size() < 2 || total <= 0.0 || count < 2) {
    if (pieces) *pieces = {1, static_cast<int>(path.size()) - 1};
    return {path.front(), path.back()};
  }
  std::vector<VecX> out{path.front()};
  if (pieces) *pieces = {1};
  size_t k = 1;
  double covered = 0.0;  // arc length at path[k - 1]
  for (int i = 1; i < count - 1; ++i) {
    const double target = total * i / (count - 1);
    while (k < path.size() - 1 && covered + (path[k] - path[k - 1]).norm() < target) {
      covered += (path[k] - path[k - 1]).norm();
      ++k;
    }
    const double piece = (path[k] - path[k - 1]).norm();
    const double u = piece > 0.0 ? std::clamp((target - covered) / piece, 0.0, 1.0) : 0.0;
    out.push_back(path[k - 1] + u * (path[k] - path[k - 1]));
    if (pieces) pieces->push_back(static_cast<int>(k));
  }
  out.push_back(path.back());
  if (pieces) pieces->push_back(static_cast<int>(path.size()) - 1);
  return out;
}

int frames_for_spacing(const std::vector<VecX>& path, double spacing) {
  return std::max(2, static_cast<int>(std::ceil(polyline_length(path) / spacing)) + 1);
}

std::vector<VecX> resample_path(const std::vector<VecX>& path, int count) {
  return resample_along(path, count, nullptr);
}

}  // namespace untangle::solver

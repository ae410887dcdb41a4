#include "solver/smooth.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/certify.h"
#include "solver/energy.h"

namespace untangle::solver {

namespace {

double polyline_length(const std::vector<VecX>& path) {
  double length = 0.0;
  for (size_t k = 1; k < path.size(); ++k) length += (path[k] - path[k - 1]).norm();
  return length;
}


// As resample_path; pieces[i] = index of the path vertex that ends the piece holding sample i.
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

class Smoother {
 public:
  // margin: the clearance a smoothed step keeps where the raw path had more than that.
  Smoother(const rig::Skeleton& skeleton, const rig::Body& body, double margin)
      : checker_(skeleton, body), margin_(margin) {}

  // Clearances of q (#pairs); returns false when q is at or below `margin`.
  bool clear(const VecX& q, std::vector<double>& clearances, double margin = 0.0) const {
    return checker_.energy().evaluate(q, &clearances).min_clearance > margin;
  }
  double min_clearance(const VecX& q) const { return checker_.energy().evaluate(q).min_clearance; }

  // A straight step certified above `margin`; rejects quickly on a coarse sample first.
  bool straight(const VecX& a, const std::vector<double>& ca, const VecX& b, const std::vector<double>& cb,
                double margin) const {
    std::vector<double> scratch;
    constexpr int kSamples = 6;
    if ((b - a).norm() > 0.2)
      for (int i = 1; i < kSamples; ++i)
        if (!clear(a + (b - a) * (static_cast<double>(i) / kSamples), scratch, margin)) return false;
    return checker_.step_clear(a, ca, b, cb, margin);
  }

  // Greedy: from each kept pose jump to the farthest later pose in reach (halving the jump). A
  // shortcut keeps the margin, or 90% of the least clearance the raw path had over the run it replaces.
  std::vector<VecX> shortcut(const std::vector<VecX>& path) const {
    std::vector<double> raw(path.size());
    for (size_t k = 0; k < path.size(); ++k) raw[k] = min_clearance(path[k]);
    std::vector<VecX> out{path.front()};
    std::vector<double> ci, cj;
    const int last = static_cast<int>(path.size()) - 1;
    int i = 0;
    clear(path[0], ci);
    while (i < last) {
      int jump = last - i;
      for (;;) {
        clear(path[i + jump], cj);
        const double least = *std::min_element(raw.begin() + i, raw.begin() + i + jump + 1);
        if (jump == 1 || straight(path[i], ci, path[i + jump], cj, std::min(margin_, 0.9 * least))) break;
        jump /= 2;
      }
      i += jump;
      out.push_back(path[i]);
      ci.swap(cj);
    }
    return out;
  }

  // Evenly spaced poses along a certified polyline. A chord that cuts one of the polyline's
  // corners is kept only if it is certified too; otherwise the corner poses are put back.
  std::vector<VecX> resample(const std::vector<VecX>& path, int count) const {
    std::vector<int> piece;
    const std::vector<VecX> even = resample_along(path, count, &piece);
    std::vector<VecX> out{even.front()};
    std::vector<double> ca, cb;
    clear(even.front(), ca);
    for (size_t i = 1; i < even.size(); ++i) {
      clear(even[i], cb);
      if (piece[i] != piece[i - 1] && !checker_.step_clear(even[i - 1], ca, even[i], cb, 0.0))
        for (int k = piece[i - 1]; k < piece[i]; ++k) out.push_back(path[k]);
      out.push_back(even[i]);
      ca.swap(cb);
    }
    return out;
  }

  // Chaikin corner cutting: each interior vertex V is replaced by two points a quarter of the way
  // toward its neighbours, joined by a certified chord (a shorter cut is tried when that one is
  // not clear). Every cut splits the vertex's turning angle in two.
  std::vector<VecX> round_corners(std::vector<VecX> p, int iterations) const {
    std::vector<double> cl, cr;
    for (int it = 0; it < iterations && p.size() > 2; ++it) {
      std::vector<VecX> out{p.front()};
      for (size_t i = 1; i + 1 < p.size(); ++i) {
        const VecX& v = p[i];
        const double margin = std::min(margin_, 0.5 * min_clearance(v));
        bool cut = false;
        for (double ratio : {0.25, 0.125, 0.0625}) {
          const VecX left = v + ratio * (p[i - 1] - v);
          const VecX right = v + ratio * (p[i + 1] - v);
          if (clear(left, cl, margin) && clear(right, cr, margin) && straight(left, cl, right, cr, margin)) {
            out.push_back(left);
            out.push_back(right);
            cut = true;
            break;
          }
        }
        if (!cut) out.push_back(v);
      }
      out.push_back(p.back());
      p.swap(out);
    }
    return p;
  }

  // Spreads what sharp corners remain after resampling: frames turning by more than
  // `threshold` (and their neighbours) move toward their neighbours' midpoint, a move kept only
  // when both adjoining steps stay certified above the frame's margin (fixed from its clearance
  // before relaxing, so repeated moves cannot ratchet the clearance down).
  void relax_corners(std::vector<VecX>& p, double threshold_deg, int iterations) const {
    const double cos_threshold = std::cos(threshold_deg * kDegToRad);
    std::vector<std::vector<double>> c(p.size());
    std::vector<double> margin(p.size());
    for (size_t i = 0; i < p.size(); ++i) {
      clear(p[i], c[i]);
      margin[i] = std::min(margin_, 0.5 * *std::min_element(c[i].begin(), c[i].end()));
    }
    std::vector<double> cc;
    for (int it = 0; it < iterations; ++it) {
      std::vector<bool> pick(p.size(), false);
      bool any = false;
      for (size_t i = 1; i + 1 < p.size(); ++i) {
        const VecX a = p[i] - p[i - 1], b = p[i + 1] - p[i];
        const double na = a.norm(), nb = b.norm();
        if (na > 0.0 && nb > 0.0 && a.dot(b) < cos_threshold * na * nb) pick[i - 1] = pick[i] = pick[i + 1] = any = true;
      }
      if (!any) return;
      bool moved = false;
      for (size_t i = 1; i + 1 < p.size(); ++i) {
        if (!pick[i]) continue;
        // Toward the midpoint, plus a push down the energy so the band can bulge away from the
        // obstacle it bends around instead of cutting into it.
        const VecX pull = 0.5 * (p[i - 1] + p[i + 1]) - p[i];
        VecX gradient;
        checker_.energy().evaluate_with_gradient(p[i], gradient);
        const VecX push = gradient.norm() > 0.0 ? VecX(-gradient * (pull.norm() / gradient.norm())) : VecX(VecX::Zero(p[i].size()));
        for (double rate : {0.5, 0.25}) {
          const VecX candidate = p[i] + rate * (pull + push);
          if (!clear(candidate, cc, margin[i])) continue;
          if (straight(p[i - 1], c[i - 1], candidate, cc, margin[i]) &&
              straight(candidate, cc, p[i + 1], c[i + 1], margin[i])) {
            p[i] = candidate;
            c[i].swap(cc);
            moved = true;
            break;
          }
        }
      }
      if (!moved) return;
    }
  }

 private:
  MotionChecker checker_;
  double margin_;
};

}  // namespace

int frames_for_spacing(const std::vector<VecX>& path, double spacing) {
  return std::max(2, static_cast<int>(std::ceil(polyline_length(path) / spacing)) + 1);
}

std::vector<VecX> resample_path(const std::vector<VecX>& path, int count) {
  return resample_along(path, count, nullptr);
}


std::vector<VecX> smooth_path(const rig::Skeleton& skeleton, const rig::Body& body, const std::vector<VecX>& path,
                              double spacing, const SmoothOptions& options) {
  if (path.size() < 3) return path;
  const Smoother smoother(skeleton, body, options.margin);

  const std::vector<VecX> straightened = smoother.shortcut(path);
  const std::vector<VecX> rounded = smoother.round_corners(straightened, options.corner_cuts);
  std::vector<VecX> frames = smoother.resample(rounded, frames_for_spacing(rounded, spacing));
  smoother.relax_corners(frames, options.corner_threshold_deg, options.relax_iterations);
  return frames;
}

}  // namespace untangle::solver

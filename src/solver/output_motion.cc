#include "solver/output_motion.h"

#include "solver/smooth.h"

namespace untangle::solver {

OutputMotion make_output_motion(const rig::Skeleton& skeleton, const rig::Body& body, const std::vector<VecX>& raw_path,
                                const OutputMotionOptions& options) {
  OutputMotion out = shape_output_motion(skeleton, body, raw_path, options);
  check_output_motion(skeleton, body, raw_path, options, out);
  return out;
}

namespace {

// The frames, smoothed (certify_steps: SmoothOptions') or not, unchecked.
OutputMotion shaped(const rig::Skeleton& skeleton, const rig::Body& body, const std::vector<VecX>& raw_path,
                    const OutputMotionOptions& options, bool certify_steps) {
  OutputMotion out;
  out.motion.fps = options.fps;
  const double spacing = options.speed / options.fps;
  // What --no-smooth writes: the raw path resampled at the output spacing.
  const std::vector<VecX> plain = resample_path(raw_path, frames_for_spacing(raw_path, spacing));
  out.smoothed = options.smooth;
  SmoothOptions smoothing;
  smoothing.pins = options.pins;
  smoothing.corner_threshold_deg = options.corner_threshold_deg;
  smoothing.certify_steps = certify_steps;
  out.motion.frames = out.smoothed ? smooth_path(skeleton, body, raw_path, spacing, smoothing) : plain;
  out.keys = rig::keyed_from_motion(skeleton, out.motion);
  // Smoothing that leaves a corner sharper than the unsmoothed motion's (pins can hold a shortcut's
  // end away from where it would round) is no smoothing: the unsmoothed motion is written instead.
  out.metrics = measure_rotations(out.keys.rotation);
  if (out.smoothed) {
    // Only whether the unsmoothed motion has a sharper corner matters; it nearly always has, early on.
    const PathMetrics unsmoothed = measure_path(skeleton, plain, out.metrics.sharpest_corner);
    if (out.metrics.sharpest_corner > unsmoothed.sharpest_corner) {
      out.motion.frames = plain;
      out.keys = rig::keyed_from_motion(skeleton, out.motion);
      out.smoothed = false;
      out.metrics = unsmoothed;
    }
  }
  return out;
}

}  // namespace

OutputMotion shape_output_motion(const rig::Skeleton& skeleton, const rig::Body& body,
                                 const std::vector<VecX>& raw_path, const OutputMotionOptions& options) {
  return shaped(skeleton, body, raw_path, options, options.certify_smoothing);
}

void check_output_motion(const rig::Skeleton& skeleton, const rig::Body& body, const std::vector<VecX>& raw_path,
                         const OutputMotionOptions& options, OutputMotion& out) {
  const MotionChecker checker(skeleton, body);
  if (out.keys.rotation.size() != out.motion.frames.size()) out.keys = rig::keyed_from_motion(skeleton, out.motion);
  out.check = checker.check_keyed(out.keys);
  if (!out.check.intersection_free && out.smoothed && !options.certify_smoothing && !out.resmoothed) {
    // A sampled step came too close between its samples: smoothed again, every step certified.
    out = shaped(skeleton, body, raw_path, options, /*certify_steps=*/true);
    out.resmoothed = true;
    out.check = checker.check_keyed(out.keys);
  }
  if (!out.check.intersection_free) {
    // A resampled chord cut a corner of the raw path too close: the raw states are each certified.
    out.motion.frames = raw_path;
    out.keys = rig::keyed_from_motion(skeleton, out.motion);
    out.smoothed = false;
    out.metrics = measure_rotations(out.keys.rotation);
    out.check = checker.check_keyed(out.keys);
  }
  out.ok = out.check.intersection_free;
}

}  // namespace untangle::solver

#pragma once
// Smooth output motion. The raw solver path is jagged (the paper says its motions look
// unnatural); this straightens it while keeping it certified intersection-free:
//   1. shortcut: replace runs of the path by straight segments wherever they are certified;
//   2. spread the corners that leaves over coarse frames (a few output spacings apart), then round
//      them by certified Chaikin cuts;
//   3. resample at the output spacing (a chord that is not certified keeps the corner poses) and
//      relax the sharp corners still left.
// No stage after the shortcut comes closer than the shortcut came anywhere (or the margin).
// The result's poses are the output frames: every step between them is certified (or sampled, see
// SmoothOptions::certify_steps), and poses stay within the joint limits (each lies on a straight
// step between poses that are, or is clamped).
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/motion.h"
#include "rig/pin.h"
#include "rig/skeleton.h"
#include "solver/polyline.h"  // resample_path and frames_for_spacing, which callers of smoothing use too

namespace untangle::solver {

struct SmoothOptions {
  double margin = 0.01;  // clearance kept (metres) where the raw path had more
  int corner_cuts = 3;   // Chaikin rounds on the coarse frames
  double corner_threshold_deg = 5.0;  // frames turning more than this are relaxed afterwards
  int relax_iterations = 150;
  // Pinned joints stay on their targets (within 1 mm, or as closely as the raw path held them):
  // every smoothed pose and sampled step is checked, and relaxed poses are corrected back onto them.
  std::vector<rig::Pin> pins;
  // Off: a straight step is judged at its samples only (at most about two output frames apart, each
  // kept above the margin), not certified between them, for a caller that certifies the whole
  // result anyway and smooths again with this on when that fails (make_output_motion). On the
  // bench's 78 cases not one of 7,255 step certifications refused a step its samples had passed,
  // and they were 15-43% of the smoothing's instructions on the six bench pairs.
  bool certify_steps = true;
};

// Poses about `spacing` radians apart (joint-coordinate norm); endpoints kept exactly.
std::vector<VecX> smooth_path(const rig::Skeleton& skeleton, const rig::Body& body, const std::vector<VecX>& path,
                              double spacing, const SmoothOptions& options = {});

}  // namespace untangle::solver

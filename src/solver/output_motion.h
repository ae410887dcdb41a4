#pragma once
// From a raw solver path to the motion people get, the same for the CLI and the editor: smoothed
// (pinned joints held on their pins), at a fixed frame rate, and checked at every instant as glTF
// players will slerp it. The smoothing judges its steps at samples only (SmoothOptions::
// certify_steps; unless OutputMotionOptions::certify_smoothing), since this check certifies the
// whole motion anyway; if the check fails, the path is smoothed again with every step certified,
// and if that fails too, the raw certified states are used instead.
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/motion.h"
#include "rig/pin.h"
#include "rig/skeleton.h"
#include "solver/certify.h"
#include "solver/path_metrics.h"
#include "solver/smooth.h"

namespace untangle::solver {

struct OutputMotionOptions {
  double fps = 30.0;
  double speed = 1.5;    // joint-coordinate radians per second
  bool smooth = true;
  double corner_threshold_deg = SmoothOptions{}.corner_threshold_deg;  // frames turning more are relaxed
  std::vector<rig::Pin> pins;  // the run's pins: smoothing holds them (see SmoothOptions::pins)
  // On: the smoothing certifies every step itself (SmoothOptions::certify_steps) the first time,
  // for routes that pass close to their capsules by design (repair's reroute, on grown capsules:
  // there sampling alone takes steps certification refuses, and the repairs were tuned on these).
  bool certify_smoothing = false;
};

struct OutputMotion {
  rig::Motion motion;
  rig::KeyedMotion keys;  // motion as glTF plays it (rig::keyed_from_motion): checked, measured and written
  bool smoothed = false;
  bool ok = false;    // the motion passed its check (false only on a solver bug)
  bool resmoothed = false;  // the sampled smoothing failed the check and was run again, certifying its steps
  MotionCheck check;  // of the motion as written
  PathMetrics metrics;  // of motion.frames (measured while choosing them; callers need not again)
};

OutputMotion make_output_motion(const rig::Skeleton& skeleton, const rig::Body& body, const std::vector<VecX>& raw_path,
                                const OutputMotionOptions& options = {});

// make_output_motion's two halves, for callers that time them (untangle-bench --peers): the frames
// (smoothed or not, unchecked), then the check, which smooths again certifying every step, then
// falls back to the raw states (`options` as given to shape_output_motion).
OutputMotion shape_output_motion(const rig::Skeleton& skeleton, const rig::Body& body,
                                 const std::vector<VecX>& raw_path, const OutputMotionOptions& options = {});
void check_output_motion(const rig::Skeleton& skeleton, const rig::Body& body, const std::vector<VecX>& raw_path,
                         const OutputMotionOptions& options, OutputMotion& out);

}  // namespace untangle::solver

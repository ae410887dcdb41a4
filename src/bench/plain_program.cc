// untangle-bench-plain: the yardstick for untangle-cli's start-up in untangle-bench. A plain Eigen
// program of about the same size — it links the solver, which is Eigen and the C++ library only —
// that answers --help the way untangle-cli does. Anything untangle-cli --help costs beyond it is
// what its libraries cost to load.
#include <cstdio>
#include <string>

#include "rig/body.h"
#include "rig/motion.h"
#include "solver/interpolate.h"
#include "solver/repair.h"
#include "solver/smooth.h"
#include "solver/unfold.h"

using namespace untangle;

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--help") {
    std::printf("usage: untangle-bench-plain [--help]\n  unfolds, walks, smooths and repairs a two-capsule rig\n");
    return 0;
  }
  // The solver's code has to be used for it to be linked (and to make the binary its size).
  rig::Joint root, tip;
  root.name = "root";
  tip.name = "tip";
  tip.parent = 0;
  tip.offset = Vec3(0.0, 0.5, 0.0);
  tip.radius = 0.05;
  const rig::Skeleton skeleton({root, tip}, Eigen::Isometry3d::Identity());
  const rig::Body body = rig::build_body(skeleton);
  const VecX rest = VecX::Zero(skeleton.coordinate_count());
  const solver::UnfoldResult unfolded = solver::unfold(skeleton, body, rest);
  const solver::InterpolateResult walked = solver::interpolate(skeleton, body, rest, unfolded.path.back());
  const std::vector<VecX> smooth = solver::smooth_path(skeleton, body, walked.path, 0.05);
  rig::Motion motion;
  motion.frames = smooth;
  const solver::RepairResult repaired = solver::repair_clip(skeleton, body, rig::keyed_from_motion(skeleton, motion));
  std::printf("%zu poses, %s\n", smooth.size(), repaired.clean ? "clean" : "not clean");
  return 0;
}

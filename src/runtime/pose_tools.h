#pragma once
// The editor's direct line to the solver on the UI thread, for work too small to send to the solver
// thread: the drag IK and coordinate turns of a pose being edited (solver/pose_drag.h, the same
// certified steps the solver runs), and readings of a pose's energy and clearances. The editor (ui)
// goes through this and the solver thread, never to the solver itself.
#include <string>
#include <utility>
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/pin.h"
#include "rig/skeleton.h"
#include "solver/energy.h"
#include "solver/pose_drag.h"

namespace untangle::runtime {

using DragOptions = solver::DragOptions;
using DragResult = solver::DragResult;
using solver::drag_chain;  // the joints a drag moves (the editor shows how many)

struct PoseReading {
  double energy = 0.0;
  double min_clearance = 0.0;  // metres, of the closest pair
  int closest_pair = -1;       // index into Body::pairs
  // The closest pair that a limb can change (index, clearance in metres; -1 and +inf if none).
  // Pairs only the spine can move (a hip capsule and the chest, next-but-one spine segments)
  // sit a fixed few centimetres apart and would hold min_clearance there whatever the limbs do.
  int closest_limb_pair = -1;
  double limb_clearance = 0.0;
};

// A pair at or below this clearance is touching: the solver refuses it (infinite energy) and a
// collision-aware drag cannot move the limbs involved apart.
constexpr double kTouching = 0.0;

class PoseTools {
 public:
  // Keeps references: skeleton and body must outlive the tools.
  PoseTools(const rig::Skeleton& skeleton, const rig::Body& body);

  // Moves the chain above `joint` toward `target` (solver::PoseDragger::drag).
  DragResult drag(const VecX& q, int joint, const Vec3& target, const std::vector<rig::Pin>& pins,
                  const DragOptions& options) const;
  // Turns coordinate k by up to `radians` (solver::PoseDragger::turn).
  DragResult turn(const VecX& q, int k, double radians, const DragOptions& options) const;

  PoseReading read(const VecX& q) const;
  // #pairs clearances of q (metres).
  std::vector<double> clearances(const VecX& q) const;
  // The closest pair between what `joint` carries (it and every joint below it) and the rest of
  // the body: how far the limb being posed is from everything else. {-1, +inf} when none.
  std::pair<int, double> closest_to(const VecX& q, int joint) const;
  // The pairs of q at or below `margin` (metres), closest first.
  std::vector<int> touching_pairs(const VecX& q, double margin = kTouching) const;
  // "LeftForeArm->LeftHand and Spine->Chest": a pair in the segment names info prints.
  std::string pair_name(int pair) const;
  // Whether a limb can change the pair's clearance (see PoseReading::closest_limb_pair).
  bool limb_pair(int pair) const { return limb_pair_[pair]; }

 private:
  const rig::Skeleton& skeleton_;
  const rig::Body& body_;
  std::vector<bool> limb_pair_;  // #pairs
  solver::PoseDragger dragger_;
  solver::RepulsiveEnergy energy_;
};

}  // namespace untangle::runtime

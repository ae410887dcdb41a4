#pragma once
// The editor's direct line to the solver on the UI thread, for work too small to send to the solver
// thread: the drag IK and coordinate turns of a pose being edited (solver/pose_drag.h, the same
// certified steps the solver runs), and readings of a pose's energy and clearances. The editor (ui)
// goes through this and the solver thread, never to the solver itself.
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
};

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

 private:
  solver::PoseDragger dragger_;
  solver::RepulsiveEnergy energy_;
};

}  // namespace untangle::runtime

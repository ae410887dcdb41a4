#pragma once
// Drag IK: moves the chain above a joint so the joint follows a target point, through the
// solver's own constraint projection (the target is one more pin row, next to the user's pins and
// the joint limits), and — collision-aware, the default — scales every step by the certified
// fraction so no limb passes through another while a small push down the repulsive energy lets
// limbs slide around each other instead of stopping dead.
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"
#include "rig/skeleton.h"
#include "solver/certify.h"
#include "solver/constraints.h"
#include "solver/energy.h"

namespace untangle::solver {

struct DragOptions {
  bool collision_aware = true;
  // Joints that move, counted up from the dragged joint's parent (0: every joint above it, the
  // whole body). By default the limb: up to the joint whose parent branches (hand -> shoulder,
  // foot -> hip, head -> neck), as Blender's auto-IK does; the rest of the body holds still.
  int chain_length = kLimbChain;
  static constexpr int kLimbChain = -1;
  double max_step = 0.08;   // radians (joint-coordinate norm) per iteration
  int iterations = 12;      // per call: one call per frame while the mouse moves
  double keep = 0.5;        // a step uses at most this fraction of a pair's clearance
  // Collision-aware, a step uses only the clearance beyond this (metres): pressed against another
  // limb, the dragged one stops this far from it instead of creeping to contact frame after frame.
  double margin = 0.003;
  double slide = 0.01;      // radians of energy descent mixed into each collision-aware step
};

struct DragResult {
  VecX pose;
  double distance = 0.0;  // metres left between the joint and the target
  bool blocked = false;   // a certified step had to be cut short (a limb was in the way)
};

// The joints a drag of `joint` moves: its ancestors from the parent up, `chain_length` of them
// (0: all but the root), or with DragOptions::kLimbChain up to and including the first whose parent
// branches into several limbs. Never the root.
std::vector<int> drag_chain(const rig::Skeleton& skeleton, int joint, int chain_length);

class PoseDragger {
 public:
  PoseDragger(const rig::Skeleton& skeleton, const rig::Body& body);

  // q  #coordinates start pose. Returns the pose after options.iterations steps toward target.
  DragResult drag(const VecX& q, int joint, const Vec3& target, const std::vector<Pin>& pins,
                  const DragOptions& options) const;

  // Turns coordinate k of q by up to `radians`, within its limits; collision-aware, each piece
  // (at most options.max_step) is scaled by the certified fraction of the current clearances, so
  // the turn stops short of another limb instead of passing through it.
  DragResult turn(const VecX& q, int k, double radians, const DragOptions& options) const;

 private:
  // Whether all of `step` from q may be taken although the certified fraction is less: no pair
  // can touch along it, and none ends closer than before inside the margin. before: q's clearances.
  bool whole_step_keeps_clear(const VecX& q, const VecX& step, const std::vector<double>& before,
                              double margin) const;

  const rig::Skeleton& skeleton_;
  const rig::Body& body_;
  RepulsiveEnergy energy_;
  ClearanceBound bound_;
};

}  // namespace untangle::solver

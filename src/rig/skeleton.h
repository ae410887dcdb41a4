#pragma once
// The skeleton: joints in topological order (a parent always comes before its children), their
// rest frames, the frames their coordinates turn in, and which of the three Euler coordinates of
// each joint may move.
//
// A pose is the vector q of all joint coordinates, 3 per joint in the order (x, y, z) of
// euler.h: q.segment<3>(3 * j) belongs to joint j. Locked axes stay in q (with the value the
// pose gave them); the solver simply never moves them. The root never moves: self-collision does
// not depend on where the whole body stands.
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/types.h"

namespace untangle::rig {

struct AngleRange {
  double lo = -std::numeric_limits<double>::infinity();  // radians
  double hi = std::numeric_limits<double>::infinity();
  bool locked() const { return lo == hi; }
};

struct Joint {
  std::string name;
  int parent = -1;                // index of the parent joint, -1 for the root
  Vec3 offset = Vec3::Zero();     // origin in the parent's frame, metres
  Quat rest = Quat::Identity();   // local rotation at q = 0
  // Frame the coordinates turn in, relative to rest: local = rest · axes · E(q) · axes⁻¹. Exporters'
  // rest frames (bone-aligned, any roll) give their x, y, z no anatomical meaning; `axes` lets the
  // three coordinates be flexion, abduction and twist whatever the rest frame is.
  Quat axes = Quat::Identity();
  std::array<AngleRange, 3> limits;  // of the x, y, z coordinates; infinite when free
  bool has_limits = false;        // false: a free ball joint
  double radius = -1.0;           // capsule radius of the segment parent -> this joint; < 0: not given
  // A capsule beyond a leaf (head, hand, foot): from this joint's origin to `tip`, in this joint's
  // frame (metres), of radius tip_radius; tip_radius < 0: none.
  Vec3 tip = Vec3::Zero();
  double tip_radius = -1.0;
  // Fixed joints are never moved by the solver: helpers that carry no skin (IK targets, poles,
  // controls, sockets) and the joints above the body that only turn it as a whole.
  bool fixed = false;
};

class Skeleton {
 public:
  Skeleton() = default;
  // joints must be in topological order with exactly one root at index 0.
  // root_frame places the root's parent frame in the world (folded non-joint ancestors).
  Skeleton(std::vector<Joint> joints, const Eigen::Isometry3d& root_frame);

  int joint_count() const { return static_cast<int>(joints_.size()); }
  int coordinate_count() const { return 3 * joint_count(); }
  const Joint& joint(int j) const { return joints_[j]; }
  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<int>& children(int j) const { return children_[j]; }
  const Eigen::Isometry3d& root_frame() const { return root_frame_; }
  int find(const std::string& name) const;  // -1 when absent
  // Whether joint j's axes differ from its rest frame (forward kinematics skips a multiply when not).
  bool has_turned_axes(int j) const { return turned_axes_[j]; }

  // Whether coordinate k of q may move (root and locked axes may not).
  bool is_free(int k) const { return free_[k] != 0; }
  // Box limits of coordinate k (infinite when free of limits).
  double lower(int k) const { return lower_[k]; }
  double upper(int k) const { return upper_[k]; }
  int free_count() const { return free_count_; }

  // True when `ancestor` lies on the path from `j` to the root (j itself included).
  bool is_ancestor_or_self(int ancestor, int j) const;

 private:
  std::vector<Joint> joints_;
  std::vector<std::vector<int>> children_;
  // Per coordinate, laid out flat: the solver reads them for every coordinate of every step
  // (the projection's active set, the step's room to the limits), where a bit vector and the
  // joint's limits behind a division by 3 were a tenth of an interpolation step's own work.
  std::vector<char> free_;
  std::vector<double> lower_, upper_;
  std::vector<bool> turned_axes_;
  int free_count_ = 0;
  Eigen::Isometry3d root_frame_ = Eigen::Isometry3d::Identity();
};

// Whether the joint's coordinates turn in its rest frame: exactly the identity, so that such joints
// keep the arithmetic (and the bits) of the plain rest · E(q) convention.
inline bool has_identity_axes(const Joint& joint) {
  const Quat& a = joint.axes;
  return a.x() == 0.0 && a.y() == 0.0 && a.z() == 0.0 && std::abs(a.w()) == 1.0;
}

// The pose in which every coordinate is zero (the rest pose).
inline VecX rest_pose(const Skeleton& s) { return VecX::Zero(s.coordinate_count()); }

// Clamps q into the joint limits (coordinate by coordinate).
VecX clamp_to_limits(const Skeleton& s, const VecX& q);

}  // namespace untangle::rig

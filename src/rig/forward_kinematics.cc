#include "rig/forward_kinematics.h"

#include <cmath>

#include "rig/euler.h"

namespace untangle::rig {

namespace {
// m <- m * R, where R turns by `angle` about the axis completing (a, b) to a right-handed frame:
// column a becomes cos a + sin b, column b becomes -sin a + cos b.
inline void turn_columns(Mat3& m, int a, int b, double angle) {
  if (angle == 0.0) return;
  const double c = std::cos(angle), s = std::sin(angle);
  const Vec3 ca = m.col(a), cb = m.col(b);
  m.col(a) = c * ca + s * cb;
  m.col(b) = c * cb - s * ca;
}

inline bool is_identity(const Quat& r) { return r.x() == 0.0 && r.y() == 0.0 && r.z() == 0.0 && r.w() == 1.0; }

// Joint j's rotation from its coordinates and its parent's world rotation (the axes as it goes).
inline void turn_joint(const Skeleton& skeleton, const VecX& q, int j, const Mat3& parent_rotation, JointFrames& out) {
  const Joint& joint = skeleton.joint(j);
  const double x = q[3 * j], y = q[3 * j + 1], z = q[3 * j + 2];
  // Turn the frame about its z, then y, then x axis: each turn mixes two columns, which is
  // cheaper than building and multiplying three rotation matrices. With turned axes the turns
  // happen in parent · rest · axes, and axes⁻¹ takes the result back to the joint's own frame.
  // (An identity rest, as in most rigs, multiplies by 1 and 0 only: skipping it changes no bit.)
  Mat3 m = is_identity(joint.rest) ? parent_rotation : Mat3(parent_rotation * joint.rest.toRotationMatrix());
  const bool turned = skeleton.has_turned_axes(j);
  Mat3 axes;
  if (turned) {
    axes = joint.axes.toRotationMatrix();
    m = m * axes;
  }
  out.axes[j].col(2) = m.col(2);
  turn_columns(m, 0, 1, z);
  out.axes[j].col(1) = m.col(1);
  turn_columns(m, 2, 0, y);
  out.axes[j].col(0) = m.col(0);
  turn_columns(m, 1, 2, x);
  if (turned) m = m * axes.transpose();
  out.rotation[j] = m;
}

// Every joint, or those `needed` marks, root first: its origin from its parent's frame, then its
// rotation by turn(j, parent_rotation).
template <class Turn>
void place_joints(const Skeleton& skeleton, const std::vector<char>* needed, JointFrames& out, const Turn& turn) {
  const int n = skeleton.joint_count();
  out.position.resize(n);
  out.rotation.resize(n);
  out.axes.resize(n);
  const Mat3 frame_rotation = skeleton.root_frame().linear();
  const Vec3 frame_origin = skeleton.root_frame().translation();
  for (int j = 0; j < n; ++j) {
    if (needed && !(*needed)[j]) continue;
    const Joint& joint = skeleton.joint(j);
    const Mat3& parent_rotation = joint.parent < 0 ? frame_rotation : out.rotation[joint.parent];
    out.position[j] = joint.parent < 0 ? Vec3(frame_origin + frame_rotation * joint.offset)
                                       : Vec3(out.position[joint.parent] + parent_rotation * joint.offset);
    turn(j, parent_rotation);
  }
}
}  // namespace

void forward_kinematics(const Skeleton& skeleton, const VecX& q, JointFrames& out) {
  place_joints(skeleton, nullptr, out, [&](int j, const Mat3& parent) { turn_joint(skeleton, q, j, parent, out); });
}

void forward_kinematics_of(const Skeleton& skeleton, const VecX& q, const std::vector<char>& needed, JointFrames& out) {
  place_joints(skeleton, &needed, out, [&](int j, const Mat3& parent) { turn_joint(skeleton, q, j, parent, out); });
}

void frames_from_rotations(const Skeleton& skeleton, const std::vector<Quat>& local, const std::vector<char>* needed,
                           JointFrames& out) {
  place_joints(skeleton, needed, out, [&](int j, const Mat3& parent) {
    out.rotation[j] = parent * local[j].normalized().toRotationMatrix();
  });
}

Quat local_rotation(const Joint& joint, const Vec3& e) {
  if (has_identity_axes(joint)) return (joint.rest * euler_to_quat(e)).normalized();
  return (joint.rest * joint.axes * euler_to_quat(e) * joint.axes.conjugate()).normalized();
}

double limit_violation(const Joint& joint, const Vec3& e) {
  double v = 0.0;
  for (int a = 0; a < 3; ++a) {
    const AngleRange& r = joint.limits[a];
    if (e[a] < r.lo) v += r.lo - e[a];
    if (e[a] > r.hi) v += e[a] - r.hi;
  }
  return v;
}

Vec3 coordinates_from_local_rotation(const Joint& joint, const Quat& local) {
  Quat relative = joint.rest.conjugate() * local.normalized();
  if (!has_identity_axes(joint)) relative = joint.axes.conjugate() * relative * joint.axes;
  const Vec3 first = matrix_to_euler(relative.toRotationMatrix());
  // The twin (|y| > 90°) only when it lies inside the limits and the first solution does not: a
  // rotation outside the limits either way keeps the first, whose axes mean what they say (the
  // twin of a slightly bent elbow has its hinge turned half round). Worked out only when needed:
  // the keyed check converts every joint of every instant it bisects.
  if (inside_limits(joint, first)) return first;
  const Vec3 twin = euler_twin(first);
  return inside_limits(joint, twin) ? twin : first;
}

std::vector<Vec3> joint_positions(const Skeleton& skeleton, const VecX& q) {
  JointFrames frames;
  forward_kinematics(skeleton, q, frames);
  return frames.position;
}

}  // namespace untangle::rig

// match_pose: a pose read from one file, expressed on another file's skeleton. Files of the same
// character may list their nodes in different orders (the bench's pose files do), so joints are
// matched by name, and local rotations (not coordinates) are carried over: the two files may
// even disagree on rest rotations.
#include "io/character.h"
#include "rig/forward_kinematics.h"

namespace untangle::io {

namespace {

std::string parent_name(const rig::Skeleton& s, int j) {
  const int p = s.joint(j).parent;
  return p < 0 ? "(none: the root)" : "'" + s.joint(p).name + "'";
}

}  // namespace

StatusOr<VecX> match_pose(const Character& target, const Character& source) {
  const rig::Skeleton& ts = target.skeleton;
  const rig::Skeleton& ss = source.skeleton;
  const std::string files = target.path + " and " + source.path;
  if (source.pose.size() != ss.coordinate_count())
    return invalid_input(source.path + ": its pose does not match its skeleton");
  for (int j = 0; j < ts.joint_count(); ++j) {
    const std::string& name = ts.joint(j).name;
    const int s = ss.find(name);
    if (s < 0) return invalid_input(files + " have different skeletons: joint '" + name + "' is missing from " + source.path);
    if (parent_name(ts, j) != parent_name(ss, s))
      return invalid_input(files + " have different skeletons: the parent of joint '" + name + "' is " +
                           parent_name(ts, j) + " in " + target.path + " but " + parent_name(ss, s) + " in " + source.path);
  }
  for (int s = 0; s < ss.joint_count(); ++s)
    if (ts.find(ss.joint(s).name) < 0)
      return invalid_input(files + " have different skeletons: joint '" + ss.joint(s).name + "' is missing from " +
                           target.path);

  VecX q(ts.coordinate_count());
  for (int j = 0; j < ts.joint_count(); ++j) {
    const int s = ss.find(ts.joint(j).name);
    const Quat local = rig::local_rotation(ss.joint(s), source.pose.segment<3>(3 * s));
    q.segment<3>(3 * j) = rig::coordinates_from_local_rotation(ts.joint(j), local);
  }
  return q;
}

}  // namespace untangle::io

#include "rig/body.h"

#include <algorithm>

#include "rig/segment_distance.h"

namespace untangle::rig {

namespace {

double rest_height(const Skeleton& skeleton) {
  const std::vector<Vec3> p = joint_positions(skeleton, rest_pose(skeleton));
  Vec3 lo = p[0], hi = p[0];
  for (const Vec3& x : p) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  return (hi - lo).maxCoeff();
}

std::string segment_name(const Skeleton& skeleton, int joint, int child) {
  if (skeleton.children(joint).size() == 1) return skeleton.joint(joint).name;
  return skeleton.joint(joint).name + "->" + skeleton.joint(child).name;
}

bool share_joint(const Segment& s, const Segment& t) {
  return s.joint == t.joint || s.joint == t.child || s.child == t.joint || s.child == t.child;
}

}  // namespace

Body build_body(const Skeleton& skeleton) {
  Body body;
  const double min_length = kMinSegmentFraction * rest_height(skeleton);
  for (int c = 1; c < skeleton.joint_count(); ++c) {
    const Joint& child = skeleton.joint(c);
    if (child.offset.norm() < min_length) {
      body.skipped.push_back({segment_name(skeleton, child.parent, c), "shorter than 2% of the body height"});
      continue;
    }
    if (child.radius < 0.0) {
      body.skipped.push_back({segment_name(skeleton, child.parent, c), "no radius given or fitted"});
      continue;
    }
    body.segments.push_back({child.parent, c, child.radius, segment_name(skeleton, child.parent, c)});
  }
  JointFrames rest;
  forward_kinematics(skeleton, rest_pose(skeleton), rest);
  const int n = static_cast<int>(body.segments.size());
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if (share_joint(body.segments[a], body.segments[b])) continue;
      const SegmentPair pair{a, b};
      if (pair_clearance(body, rest, pair) <= 0.0) {
        ++body.rest_overlap_pairs;
        continue;
      }
      body.pairs.push_back(pair);
    }
  }
  return body;
}

double pair_clearance(const Body& body, const JointFrames& frames, const SegmentPair& pair) {
  const Segment& s = body.segments[pair.a];
  const Segment& t = body.segments[pair.b];
  const ClosestPoints cp = closest_points(frames.position[s.joint], frames.position[s.child],
                                          frames.position[t.joint], frames.position[t.child]);
  return cp.distance - s.radius - t.radius;
}

}  // namespace untangle::rig

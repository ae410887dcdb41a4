#include "rig/body.h"

#include <algorithm>

#include "rig/segment_distance.h"

namespace untangle::rig {

namespace {


// Largest distance at rest from each joint to any joint of its subtree (children come after parents).
std::vector<double> subtree_reach(const Skeleton& skeleton, const std::vector<Vec3>& rest) {
  std::vector<double> reach(skeleton.joint_count(), 0.0);
  for (int j = skeleton.joint_count() - 1; j > 0; --j) {
    for (int a = skeleton.joint(j).parent; a >= 0; a = skeleton.joint(a).parent)
      reach[a] = std::max(reach[a], (rest[j] - rest[a]).norm());
  }
  return reach;
}

int lowest_common_ancestor(const Skeleton& skeleton, int a, int b) {
  for (int j = a; j >= 0; j = skeleton.joint(j).parent)
    if (skeleton.is_ancestor_or_self(j, b)) return j;
  return 0;
}

// A tip (child -1) shares only its carrying joint.
bool share_joint(const Segment& s, const Segment& t) {
  return s.joint == t.joint || s.joint == t.child || (s.child >= 0 && (s.child == t.joint || s.child == t.child));
}

}  // namespace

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
  return skeleton.joint(joint).name + (child < 0 ? " tip" : "->" + skeleton.joint(child).name);
}

Body build_body(const Skeleton& skeleton) {
  Body body;
  const double min_length = kMinSegmentFraction * rest_height(skeleton);
  for (int c = 1; c < skeleton.joint_count(); ++c) {
    const Joint& child = skeleton.joint(c);
    const std::string name = segment_name(skeleton, child.parent, c);
    if (child.offset.norm() < min_length) {
      body.skipped.push_back({name, "shorter than 2% of the body height"});
    } else if (child.radius < 0.0 && child.fixed) {
      body.skipped.push_back({name, "ends in a joint that moves no skin (an end bone or a helper)"});
    } else if (child.radius < 0.0) {
      body.skipped.push_back({name, "no radius given or fitted"});
    } else {
      body.segments.push_back({child.parent, c, child.radius, name, child.offset});
    }
  }
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const Joint& joint = skeleton.joint(j);
    if (joint.tip_radius < 0.0) continue;
    if (joint.tip.norm() < min_length) {
      body.skipped.push_back({segment_name(skeleton, j, -1), "shorter than 2% of the body height"});
      continue;
    }
    body.segments.push_back({j, -1, joint.tip_radius, segment_name(skeleton, j, -1), joint.tip});
  }
  JointFrames rest;
  forward_kinematics(skeleton, rest_pose(skeleton), rest);
  const std::vector<double> reach = subtree_reach(skeleton, rest.position);
  const double extremity = kExtremityFraction * rest_height(skeleton);
  const int n = static_cast<int>(body.segments.size());
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if (share_joint(body.segments[a], body.segments[b])) continue;
      // Fingers of one hand (toes of one foot) sit millimetres apart by design: inside one small
      // extremity their pairs would dominate the energy without untangling anything.
      if (reach[lowest_common_ancestor(skeleton, body.segments[a].joint, body.segments[b].joint)] < extremity) {
        ++body.extremity_pairs;
        continue;
      }
      const SegmentPair pair{a, b};
      if (pair_clearance(body, rest, pair) <= kRestNearMiss) {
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
  const ClosestPoints cp =
      closest_points(segment_start(frames, s), segment_end(frames, s), segment_start(frames, t), segment_end(frames, t));
  return cp.distance - s.radius - t.radius;
}

}  // namespace untangle::rig

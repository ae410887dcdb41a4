// load_character: a character file read in stages — its skins and skeleton (skeleton_read.cc), the
// skin placed in the rest pose (skin_read.cc), the capsules the file does not give (fitted here),
// joint limits (the file's, human ones, --limits), the pose, and the animations.
#include <algorithm>
#include <cmath>

#include "io/accessor.h"
#include "io/bvh_import.h"
#include "io/character.h"
#include "io/node_transform.h"
#include "io/read_parts.h"
#include "io/references.h"
#include "mesh/capsule_fit.h"
#include "mesh/skin_weld.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"
#include "rig/human_limits.h"

namespace untangle::io {

namespace {

// Radians: the float rotations of a pose that sits at a limit.
constexpr double kLimitSlack = 1e-6;

// Capsules the file does not give come from the skin. A file that gives capsule radii states its
// capsules: tips are then only those it gives.
struct CapsulesToFit {
  std::vector<int> missing;  // joints whose segment has no radius in the file
  bool tips = false;         // the file gives no radius and no tip: every tip is fitted
  bool any() const { return tips || !missing.empty(); }
};

CapsulesToFit capsules_to_fit(const std::vector<JointExtras>& extras) {
  CapsulesToFit out;
  bool any_radius = false, any_tip = false;
  for (size_t j = 1; j < extras.size(); ++j) {
    any_radius = any_radius || extras[j].has_radius;
    if (!extras[j].has_radius) out.missing.push_back(static_cast<int>(j));
  }
  for (const JointExtras& e : extras) any_tip = any_tip || e.has_tip;
  out.tips = !any_radius && !any_tip;
  return out;
}

void fit_missing_capsules(const CapsulesToFit& to_fit, std::vector<rig::Joint>& joints,
                          const Eigen::Isometry3d& root_frame, Character& ch) {
  const int count = static_cast<int>(joints.size());
  ch.radius_fitted.assign(count, false);
  ch.tip_fitted.assign(count, false);
  const std::vector<int>& missing = to_fit.missing;
  const bool fit_tips = to_fit.tips;
  if (to_fit.any()) {
    const double min_length = rig::kMinSegmentFraction * rig::rest_height(ch.skeleton);
    int refused = 0;
    const mesh::CapsuleFit fit = mesh::fit_capsules_area_weighted(ch.skeleton, ch.skin, min_length, nullptr, &refused);
    if (refused > 0)
      ch.notes.push_back("the skin is not manifold: " + std::to_string(refused) +
                         " triangles (a third face on an edge, or a pinched vertex) were left out of the fit's area weights");
    std::vector<std::string> unsupported, tips;
    for (const int j : missing) {
      if (fit.radius[j] >= 0.0) {
        joints[j].radius = fit.radius[j];
        ch.radius_fitted[j] = true;
      } else if (!joints[j].fixed) {
        unsupported.push_back(rig::segment_name(ch.skeleton, joints[j].parent, j));
      }
    }
    for (int j = 0; j < count && fit_tips; ++j) {
      if (fit.tip_radius[j] < 0.0) continue;
      joints[j].tip = fit.tip[j];
      joints[j].tip_radius = fit.tip_radius[j];
      ch.tip_fitted[j] = true;
      tips.push_back(joints[j].name);
    }
    ch.skeleton = rig::Skeleton(joints, root_frame);
    std::vector<std::string> segments;
    for (const int j : missing)
      if (ch.radius_fitted[j]) segments.push_back(rig::segment_name(ch.skeleton, joints[j].parent, j));
    if (!segments.empty()) ch.notes.push_back("fitted capsule radii from the skin for " + join_names(segments));
    for (std::string& t : tips) t += " tip";
    if (!tips.empty()) ch.notes.push_back("fitted tip capsules (to the end of their skin): " + join_names(tips));
    if (!unsupported.empty())
      ch.notes.push_back(std::to_string(unsupported.size()) + " segments have too little skin of their own to fit a "
                         "capsule (their skin counts for the neighbouring capsules): " + join_names(unsupported));
  }

}

// Joints the file gives no limits get human ones when the skeleton is a humanoid; --limits win.
Status apply_limits(const std::vector<LimitOverride>& limits, std::vector<rig::Joint>& joints,
                    const Eigen::Isometry3d& root_frame, const std::string& path, Character& ch) {
  const int count = static_cast<int>(joints.size());
  const rig::HumanoidLabels labels = rig::recognise_humanoid(ch.skeleton);
  bool any_without_limits = false;
  for (int j = 1; j < count; ++j) any_without_limits = any_without_limits || (!joints[j].has_limits && !joints[j].fixed);
  if (any_without_limits) {
    if (labels.scheme.empty()) {
      ch.notes.push_back("no joint limits in the file and not a humanoid (" + labels.why_not + "): joints are free ball joints");
    } else {
      ch.limit_report = rig::apply_human_limits(ch.skeleton, labels, joints);
      ch.skeleton = rig::Skeleton(joints, root_frame);
      ch.notes.push_back("joints without limits in the file got human limits (a humanoid by " + labels.scheme +
                         (labels.scheme == "topology" ? "" : " names") + ")");
    }
  }
  if (!limits.empty()) {
    if (ch.limit_report.empty())
      for (const rig::Joint& joint : joints) ch.limit_report.push_back(joint.name + ": " + (joint.has_limits ? "the file's extras.limits_deg" : "free"));
    for (const LimitOverride& o : limits) {
      const int j = ch.skeleton.find(o.joint);
      if (j < 0) return invalid_input(path + ": the limits given for joint '" + o.joint + "' name no joint of its skeleton");
      joints[j].limits = o.limits;
      joints[j].axes = Quat::Identity();
      joints[j].has_limits = true;
      ch.limit_report[j] = o.joint + ": limits given on the command line (--limits)";
    }
    ch.skeleton = rig::Skeleton(joints, root_frame);
  }
  return Status::ok();
}

// A pose outside its joints' limits is taken as it is; say so, since the solver then holds those
// coordinates where they are (moving them only back toward their range).
void note_pose_outside_limits(Character& ch) {
  const int count = ch.skeleton.joint_count();
  std::vector<std::string> outside;
  for (int j = 1; j < count; ++j) {
    const rig::Joint& joint = ch.skeleton.joint(j);
    if (!joint.has_limits || joint.fixed) continue;
    for (int a = 0; a < 3; ++a) {
      const double v = ch.pose[3 * j + a];
      if (v < joint.limits[a].lo - kLimitSlack || v > joint.limits[a].hi + kLimitSlack) {
        outside.push_back(joint.name);
        break;
      }
    }
  }
  if (!outside.empty())
    ch.notes.push_back("the pose has " + std::to_string(outside.size()) + " joints outside their limits (" +
                       join_names(outside) + "): the solver holds their out-of-range coordinates or moves them back toward their range");

}

}  // namespace

StatusOr<Character> load_character(const std::string& path, const std::vector<LimitOverride>& limits,
                                   const LoadLimits& bounds, const LoadParts& parts) {
  // A motion-capture take opens as the character import-bvh would make of it (bvh_import.h).
  if (has_bvh_extension(path)) return load_bvh_character(path, limits, bounds, parts);
  auto doc_or = read_document(path, bounds.max_joints);
  if (!doc_or.is_ok()) return doc_or.status();
  const std::shared_ptr<Document> doc = *doc_or;
  const tinygltf::Model& m = doc->model;
  Character ch;
  ch.path = path;
  ch.notes = doc->notes;

  if (Status s = check_declarations(m, path); !s.is_ok()) return s;
  if (Status s = check_node_values(m, path); !s.is_ok()) return s;
  if (Status s = check_references(m, path); !s.is_ok()) return s;
  if (Status s = check_accessor_uses(m, path); !s.is_ok()) return s;
  auto parents_or = node_parents(m, path);
  if (!parents_or.is_ok()) return parents_or.status();
  const std::vector<int>& parents = *parents_or;
  auto skins = read_character_skins(m, bounds.max_joints, path, &ch.notes);
  if (!skins.is_ok()) return skins.status();
  auto raw = read_raw_skin(*doc, skins->skins, parts.skin, &ch.notes);
  if (!raw.is_ok()) return raw.status();

  auto nodes = skeleton_nodes(m, skins->skins, parents, raw->weighted, path, &ch.notes);
  if (!nodes.is_ok()) return nodes.status();
  // After the skeleton's own tree is known, so that the character's skins are judged there (with
  // the joints named); any other skin is written back, and judged here.
  if (Status s = mend_skin_roots(doc->model, parents, path, ch.notes); !s.is_ok()) return s;
  const std::vector<Mat4> world = world_matrices(m, parents);
  auto bound = read_bind_skeleton(m, *skins, parents, world, raw->weighted, *nodes, path, &ch.notes);
  if (!bound.is_ok()) return bound.status();
  std::vector<rig::Joint>& joints = bound->joints;
  const Eigen::Isometry3d& root_frame = bound->root_frame;
  ch.node_scale = bound->node_scale;
  ch.skeleton = rig::Skeleton(joints, root_frame);
  const CapsulesToFit to_fit = capsules_to_fit(bound->extras);
  if (parts.skin || to_fit.any()) {
    // A file that leaves capsules to fit is read again for its geometry (it read clean once).
    if (!raw->has_geometry) raw = read_raw_skin(*doc, skins->skins, true, nullptr);
    if (!raw.is_ok()) return raw.status();
    ch.skin = place_skin(*raw, *skins, *bound, parents, world);
    mesh::weld_coincident_vertices(ch.skin);  // capsules and statistics must not depend on how the file cut the skin
  }
  fit_missing_capsules(to_fit, joints, root_frame, ch);
  if (Status s = apply_limits(limits, joints, root_frame, path, ch); !s.is_ok()) return s;
  const SkeletonMap& map = bound->map;
  ch.pose = VecX::Zero(ch.skeleton.coordinate_count());
  for (int j = 1; j < ch.skeleton.joint_count(); ++j)
    ch.pose.segment<3>(3 * j) = rig::coordinates_from_local_rotation(ch.skeleton.joint(j), map.node_rotation[j]);
  note_pose_outside_limits(ch);

  auto animations = read_animations(*doc, map, bounds.max_keys, &ch.notes);
  if (!animations.is_ok()) return animations.status();
  ch.animations = std::move(*animations);
  ch.joint_nodes = map.joint_nodes;
  ch.document = doc;
  return ch;
}

}  // namespace untangle::io

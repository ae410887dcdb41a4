// check_same_character and match_pose: a pose read from one file, expressed on another file's
// skeleton, once the two files are known to hold one character. Files of the same character may
// list their nodes in different orders (the bench's pose files do), so joints are matched by
// name, and local rotations (not coordinates) are carried over: the two files may even disagree
// on rest rotations. Names cannot tell joints apart when a file leaves them unnamed or repeats
// one; then the skin's joint list is the only order the two files can share.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

#include "io/character.h"
#include "io/document.h"
#include "rig/forward_kinematics.h"

namespace untangle::io {

namespace {

// Whether joint j carries a name of its own in its file (the loader calls unnamed joints
// "node<N>"; with the document at hand an empty node name says so for certain).
bool has_own_name(const Character& c, int j) {
  if (c.document && j < static_cast<int>(c.joint_nodes.size())) {
    const int n = c.joint_nodes[j];
    const auto& nodes = c.document->model.nodes;
    if (n >= 0 && n < static_cast<int>(nodes.size())) return !nodes[n].name.empty();
  }
  const std::string& name = c.skeleton.joint(j).name;
  if (name.size() <= 4 || name.compare(0, 4, "node") != 0) return true;
  return !std::all_of(name.begin() + 4, name.end(), [](unsigned char ch) { return std::isdigit(ch); });
}

bool names_identify_joints(const Character& c) {
  std::set<std::string> seen;
  for (int j = 0; j < c.skeleton.joint_count(); ++j)
    if (!has_own_name(c, j) || !seen.insert(c.skeleton.joint(j).name).second) return false;
  return true;
}

// Each joint's index in the skin's joint list. The skeleton itself is ordered by the tree (see
// character_read.cc), so the skin's order is read back from the document: the skin whose joints
// are exactly the skeleton's nodes. Without a document the skeleton's order stands in.
std::vector<int> skin_order(const Character& c) {
  const int count = c.skeleton.joint_count();
  std::vector<int> order(count);
  for (int j = 0; j < count; ++j) order[j] = j;
  if (!c.document || static_cast<int>(c.joint_nodes.size()) != count) return order;
  const std::set<int> nodes(c.joint_nodes.begin(), c.joint_nodes.end());
  for (const auto& skin : c.document->model.skins) {
    if (static_cast<int>(skin.joints.size()) != count || std::set<int>(skin.joints.begin(), skin.joints.end()) != nodes)
      continue;
    for (int j = 0; j < count; ++j)
      order[j] = static_cast<int>(std::find(skin.joints.begin(), skin.joints.end(), c.joint_nodes[j]) - skin.joints.begin());
    break;
  }
  return order;
}

std::string metres(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f m", v);
  return text;
}

bool within_tolerance(double a, double b) {
  const double tolerance =
      std::max(kSameCharacterAbsoluteTolerance, kSameCharacterRelativeTolerance * std::max(std::abs(a), std::abs(b)));
  return std::abs(a - b) <= tolerance;
}

// How joints of `reference` and `other` pair up, and how to speak of them in messages.
class JointMatch {
 public:
  JointMatch(const Character& reference, const Character& other)
      : ref_(reference), other_(other), by_name_(names_identify_joints(reference) && names_identify_joints(other)) {
    if (!by_name_) {
      ref_skin_ = skin_order(reference);
      other_skin_ = skin_order(other);
    }
  }

  // "B.glb is not the same character as A.glb: "
  std::string prefix() const { return other_.path + " is not the same character as " + ref_.path + ": "; }

  // Joint j of the reference paired with a joint of the other file, or the reason there is none.
  StatusOr<std::vector<int>> pair_up() const {
    const rig::Skeleton& rs = ref_.skeleton;
    const rig::Skeleton& os = other_.skeleton;
    std::vector<int> to_other(rs.joint_count(), -1);
    if (by_name_) {
      for (int j = 0; j < rs.joint_count(); ++j) {
        to_other[j] = os.find(rs.joint(j).name);
        if (to_other[j] < 0)
          return invalid_input(prefix() + "joint '" + rs.joint(j).name + "' of " + ref_.path + " is missing from " + other_.path);
      }
      for (int s = 0; s < os.joint_count(); ++s)
        if (rs.find(os.joint(s).name) < 0)
          return invalid_input(prefix() + "it has a joint '" + os.joint(s).name + "' that " + ref_.path + " does not have");
      return to_other;
    }
    if (rs.joint_count() != os.joint_count())
      return invalid_input(prefix() + "its skin has " + std::to_string(os.joint_count()) + " joints and the skin of " +
                           ref_.path + " has " + std::to_string(rs.joint_count()) + why_by_order());
    std::vector<int> by_skin_index(os.joint_count());
    for (int s = 0; s < os.joint_count(); ++s) by_skin_index[other_skin_[s]] = s;
    for (int j = 0; j < rs.joint_count(); ++j) to_other[j] = by_skin_index[ref_skin_[j]];
    return to_other;
  }

  // "joint 'LeftHand'" or, matched by order, "skin joint 7 ('node7' in A.glb)".
  std::string joint_label(int j) const {
    const std::string name = "'" + ref_.skeleton.joint(j).name + "'";
    if (by_name_) return "joint " + name;
    return "skin joint " + std::to_string(ref_skin_[j]) + " (" + name + " in " + ref_.path + ")";
  }

  // The bone that ends at joint j, named as rig::build_body names its segment (the parent joint,
  // or "Parent->Child" where the parent has several children) so that messages agree with what
  // info and verify print; matched by order, followed by the skin joints it runs between.
  std::string bone_label(int j) const {
    const rig::Skeleton& rs = ref_.skeleton;
    const int p = rs.joint(j).parent;
    std::string name = rs.joint(p).name;
    if (rs.children(p).size() != 1) name += "->" + rs.joint(j).name;
    if (by_name_) return "bone '" + name + "'";
    return "bone '" + name + "' of " + ref_.path + " (skin joints " + std::to_string(ref_skin_[p]) + " to " +
           std::to_string(ref_skin_[j]) + ")";
  }

  // The parent of joint j of the reference (or of joint s of the other file), for messages.
  std::string parent_text(bool in_reference, int j) const {
    const rig::Skeleton& sk = in_reference ? ref_.skeleton : other_.skeleton;
    const int p = sk.joint(j).parent;
    if (p < 0) return "none (it is the root)";
    const std::string name = "'" + sk.joint(p).name + "'";
    if (by_name_) return name;
    return "skin joint " + std::to_string((in_reference ? ref_skin_ : other_skin_)[p]) + " (" + name + ")";
  }

  // Appended to messages about joints matched by order, so that the user sees why names did not count.
  std::string why_by_order() const {
    return by_name_ ? "" : " (joints are matched by their order in the skin where a file leaves them unnamed or repeats a name)";
  }

 private:
  const Character& ref_;
  const Character& other_;
  bool by_name_;
  std::vector<int> ref_skin_, other_skin_;
};

// The pairing of `reference`'s joints with `other`'s once every check has passed.
StatusOr<std::vector<int>> same_character(const Character& reference, const Character& other) {
  const JointMatch match(reference, other);
  StatusOr<std::vector<int>> paired = match.pair_up();
  if (!paired.is_ok()) return paired.status();
  const std::vector<int>& to_other = *paired;
  const rig::Skeleton& rs = reference.skeleton;
  const rig::Skeleton& os = other.skeleton;
  const std::string& a = reference.path;
  const std::string& b = other.path;

  for (int j = 0; j < rs.joint_count(); ++j) {
    const int s = to_other[j];
    const int rp = rs.joint(j).parent, op = os.joint(s).parent;
    if ((rp < 0) != (op < 0) || (rp >= 0 && to_other[rp] != op))
      return invalid_input(match.prefix() + "the parent of " + match.joint_label(j) + " is " +
                           match.parent_text(true, j) + " in " + a + " and " + match.parent_text(false, s) + " in " + b +
                           match.why_by_order());
  }
  // The root's offset is where the character stands, and it carries no capsule: bones start at 1.
  for (int j = 1; j < rs.joint_count(); ++j) {
    const int s = to_other[j];
    const double la = rs.joint(j).offset.norm(), lb = os.joint(s).offset.norm();
    if (!within_tolerance(la, lb))
      return invalid_input(match.prefix() + match.bone_label(j) + " is " + metres(la) + " long in " + a +
                           " and " + metres(lb) + " in " + b);
  }
  auto radius_text = [](const Character& c, int j) {
    const double r = c.skeleton.joint(j).radius;
    const bool fitted = j < static_cast<int>(c.radius_fitted.size()) && c.radius_fitted[j];
    return r < 0.0 ? std::string("no capsule") : "a capsule of radius " + metres(r) + (fitted ? " (fitted from its skin)" : "");
  };
  for (int j = 1; j < rs.joint_count(); ++j) {
    const int s = to_other[j];
    const double ra = rs.joint(j).radius, rb = os.joint(s).radius;
    // A negative radius means the bone has no capsule (no extras.radius and nothing to fit it from).
    if ((ra < 0.0) != (rb < 0.0) || (ra >= 0.0 && !within_tolerance(ra, rb)))
      return invalid_input(match.prefix() + match.bone_label(j) + " has " + radius_text(reference, j) +
                           " in " + a + " and " + radius_text(other, s) + " in " + b);
  }
  return paired;
}

}  // namespace

Status check_same_character(const Character& reference, const Character& other) {
  StatusOr<std::vector<int>> paired = same_character(reference, other);
  return paired.is_ok() ? Status::ok() : paired.status();
}

StatusOr<VecX> match_pose(const Character& target, const Character& source) {
  const rig::Skeleton& ts = target.skeleton;
  const rig::Skeleton& ss = source.skeleton;
  if (source.pose.size() != ss.coordinate_count())
    return invalid_input(source.path + ": its pose does not match its skeleton");
  StatusOr<std::vector<int>> paired = same_character(target, source);
  if (!paired.is_ok()) return paired.status();

  VecX q(ts.coordinate_count());
  for (int j = 0; j < ts.joint_count(); ++j) {
    const int s = (*paired)[j];
    const Quat local = rig::local_rotation(ss.joint(s), source.pose.segment<3>(3 * s));
    q.segment<3>(3 * j) = rig::coordinates_from_local_rotation(ts.joint(j), local);
  }
  return q;
}

}  // namespace untangle::io

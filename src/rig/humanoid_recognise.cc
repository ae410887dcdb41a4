// recognise_humanoid: finds the landmarks of a humanoid (hips, chest, head, and per side the upper
// arm, forearm, hand, thigh, shin and foot) from the joints' names, or failing that from the shape
// of the rest skeleton, then labels every joint from the landmarks. Both ways end in the same
// labelling, so the trunk is always the chain from the hips to where the arms branch, whatever the
// names call its joints (Rigify calls its hips "spine").
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "rig/forward_kinematics.h"
#include "rig/human_limits.h"
#include "rig/humanoid_names.h"

namespace untangle::rig {

namespace {

// A limb hanging from a joint through one child counts as long (a leg, an arm, the trunk) when it
// reaches this fraction of the rest skeleton's bounding-box diagonal; hands, feet, fingers and
// face bones stay below it.
constexpr double kLongLimbFraction = 0.2;
// A segment turned more than this from straight down is the foot (ankle -> toes), not the shin.
constexpr double kFootFromDownDeg = 40.0;
// Without fingers, the last bone of the arm is the hand's own segment when it is this much shorter
// than the forearm; otherwise the chain ends at the hand joint.
constexpr double kHandToForearmRatio = 0.75;

constexpr int kL = 0, kR = 1;

struct Landmarks {
  int hips = -1, chest = -1, head = -1;
  std::array<int, 2> upper_arm{-1, -1}, forearm{-1, -1}, hand{-1, -1}, thigh{-1, -1}, shin{-1, -1}, foot{-1, -1};
};

struct Shape {
  const Skeleton& skeleton;
  std::vector<Vec3> p;        // #joints rest positions
  std::vector<double> reach;  // #joints farthest distance from a joint to its subtree
  double diagonal = 0.0;

  explicit Shape(const Skeleton& s) : skeleton(s), p(joint_positions(s, rest_pose(s))), reach(s.joint_count(), 0.0) {
    Eigen::AlignedBox3d box;
    for (int j = 0; j < s.joint_count(); ++j) {
      box.extend(p[j]);
      for (int a = s.joint(j).parent; a >= 0; a = s.joint(a).parent)
        reach[a] = std::max(reach[a], (p[j] - p[a]).norm());
    }
    diagonal = box.diagonal().norm();
  }
  int parent(int j) const { return skeleton.joint(j).parent; }
  const std::vector<int>& children(int j) const { return skeleton.children(j); }
  bool leaf(int j) const { return children(j).empty(); }
  double span(int j, int c) const { return (p[c] - p[j]).norm() + reach[c]; }
  bool long_limb(int j, int c) const { return span(j, c) >= kLongLimbFraction * diagonal; }
  int long_count(int j) const {
    int n = 0;
    for (int c : children(j)) n += long_limb(j, c) ? 1 : 0;
    return n;
  }
  // The child carrying the most of the body (largest span); -1 for a leaf.
  int main_child(int j) const {
    int best = -1;
    for (int c : children(j))
      if (best < 0 || span(j, c) > span(j, best)) best = c;
    return best;
  }
  std::vector<int> main_chain(int from) const {
    std::vector<int> chain;
    for (int j = from; j >= 0; j = main_child(j)) chain.push_back(j);
    return chain;
  }
  bool descends(int j, int ancestor) const {
    return j >= 0 && ancestor >= 0 && skeleton.is_ancestor_or_self(ancestor, j);
  }
  int common_ancestor(int a, int b) const {
    for (; a >= 0; a = parent(a))
      if (skeleton.is_ancestor_or_self(a, b)) return a;
    return -1;
  }
};

// The hand on an arm's main chain: where the fingers branch, else by the length of the last bone.
int find_hand(const Shape& s, const std::vector<int>& chain) {
  for (size_t i = 2; i < chain.size(); ++i) {
    int fingers = 0;
    for (int c : s.children(chain[i])) fingers += s.leaf(c) ? 0 : 1;
    if (fingers >= 2) return chain[i];
  }
  if (chain.size() < 3) return -1;
  const int last = chain.back(), prev = s.parent(last), before = s.parent(prev);
  const bool own_segment = (s.p[last] - s.p[prev]).norm() < kHandToForearmRatio * (s.p[prev] - s.p[before]).norm();
  return own_segment ? prev : last;
}

// The foot on a leg's main chain: the first joint after thigh and shin whose bone leaves the vertical.
int find_foot(const Shape& s, const std::vector<int>& chain, const Vec3& down) {
  for (size_t i = 2; i + 1 < chain.size(); ++i) {
    const Vec3 bone = (s.p[chain[i + 1]] - s.p[chain[i]]).normalized();
    if (bone.dot(down) < std::cos(kFootFromDownDeg * kDegToRad)) return chain[i];
  }
  return chain.size() >= 4 ? chain[chain.size() - 2] : -1;
}

// Landmarks from names alone; an empty string when they name a humanoid, else what is missing.
std::string landmarks_from_names(const Shape& s, const std::vector<NameClue>& clues, Landmarks& m) {
  auto shallowest = [&](BodyPart part, Side side, int below) {
    for (int j = 0; j < s.skeleton.joint_count(); ++j)
      if (clues[j].part == part && clues[j].side == side && (below < 0 || s.descends(j, below)) && j != below) return j;
    return -1;
  };
  for (int k : {kL, kR}) {
    const Side side = k == kL ? Side::kLeft : Side::kRight;
    m.upper_arm[k] = shallowest(BodyPart::kUpperArm, side, -1);
    m.forearm[k] = shallowest(BodyPart::kForearm, side, m.upper_arm[k]);
    m.thigh[k] = shallowest(BodyPart::kThigh, side, -1);
    m.shin[k] = shallowest(BodyPart::kShin, side, m.thigh[k]);
    if (m.upper_arm[k] < 0 || m.forearm[k] < 0 || m.thigh[k] < 0 || m.shin[k] < 0)
      return "the names do not give both arms (upper arm, forearm) and both legs (thigh, shin)";
    m.hand[k] = shallowest(BodyPart::kHand, side, m.forearm[k]);
    if (m.hand[k] < 0) m.hand[k] = s.main_child(m.forearm[k]);
    m.foot[k] = shallowest(BodyPart::kFoot, side, m.shin[k]);
    if (m.foot[k] < 0) m.foot[k] = s.main_child(m.shin[k]);
    if (m.hand[k] < 0 || m.foot[k] < 0) return "a named arm or leg ends before the hand or foot";
  }
  m.chest = s.common_ancestor(m.upper_arm[kL], m.upper_arm[kR]);
  m.hips = s.common_ancestor(s.common_ancestor(m.thigh[kL], m.thigh[kR]), m.chest);
  if (m.chest == m.hips || s.descends(m.chest, m.thigh[kL]) || s.descends(m.thigh[kL], m.chest))
    return "the named arms do not branch from a trunk above the named legs";
  m.head = shallowest(BodyPart::kHead, Side::kCenter, m.chest);
  return "";
}

// Landmarks from the rest skeleton's shape: a joint where two legs and the trunk branch (the hips),
// up the trunk a joint where two arms branch (the chest), and above it the neck and head.
std::string landmarks_from_shape(const Shape& s, Landmarks& m) {
  std::vector<int> order(s.skeleton.joint_count());
  for (int j = 0; j < s.skeleton.joint_count(); ++j) order[j] = j;
  auto depth = [&](int j) {
    int d = 0;
    for (; j >= 0; j = s.parent(j)) ++d;
    return d;
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return depth(a) < depth(b); });
  int trunk = -1;
  for (int j : order) {
    if (s.long_count(j) < 3) continue;
    for (int c : s.children(j)) {
      if (!s.long_limb(j, c)) continue;
      for (int k : s.main_chain(c)) {
        if (s.long_count(k) < 2 || trunk >= 0) continue;
        trunk = c;
        m.chest = k;
      }
    }
    if (trunk >= 0) {
      m.hips = j;
      break;
    }
  }
  if (m.hips < 0) return "no joint branches into two legs and a trunk that carries two arms";
  const Vec3 up0 = (s.p[m.chest] - s.p[m.hips]).normalized();
  auto direction = [&](int from, int c) { return Vec3((s.p[c] - s.p[from]).stableNormalized()); };
  std::vector<int> legs, arms;
  for (int c : s.children(m.hips))
    if (c != trunk && s.long_limb(m.hips, c) && direction(m.hips, s.main_chain(c).back()).dot(-up0) > 0.5)
      legs.push_back(c);
  int neck = -1;
  for (int c : s.children(m.chest))
    if (neck < 0 ||
        direction(m.chest, s.main_chain(c).back()).dot(up0) > direction(m.chest, s.main_chain(neck).back()).dot(up0))
      neck = c;
  for (int c : s.children(m.chest))
    if (c != neck && s.long_limb(m.chest, c)) arms.push_back(c);
  if (legs.size() != 2) return "the hips do not carry exactly two legs pointing down";
  if (arms.size() != 2 || neck < 0) return "the chest does not carry two arms and a neck";
  int head = neck;
  while (s.children(head).size() == 1 && !s.leaf(s.children(head)[0])) head = s.children(head)[0];
  m.head = head;
  for (int k : {kL, kR}) {
    const std::vector<int> arm = s.main_chain(arms[k]), leg = s.main_chain(legs[k]);
    m.hand[k] = find_hand(s, arm);
    m.forearm[k] = m.hand[k] < 0 ? -1 : s.parent(m.hand[k]);
    m.upper_arm[k] = m.forearm[k] < 0 ? -1 : s.parent(m.forearm[k]);
    if (!s.descends(m.upper_arm[k], arms[k])) return "an arm is too short for upper arm, forearm and hand";
    m.foot[k] = find_foot(s, leg, -up0);
    m.shin[k] = m.foot[k] < 0 ? -1 : s.parent(m.foot[k]);
    m.thigh[k] = m.shin[k] < 0 ? -1 : s.parent(m.shin[k]);
    if (!s.descends(m.thigh[k], legs[k])) return "a leg is too short for thigh, shin and foot";
  }
  return "";
}

// Body axes: up from the hips to the head, forward where the toes point (else where the named
// left side says, else glTF's +Z).
void body_axes(const Shape& s, const Landmarks& m, bool named_sides, HumanoidLabels& out) {
  const Vec3 up = (s.p[m.head] - s.p[m.hips]).normalized();
  Vec3 toes = Vec3::Zero();
  for (int k : {kL, kR}) {
    const int t = s.main_child(m.foot[k]);
    if (t < 0) continue;
    const Vec3 v = s.p[t] - s.p[m.foot[k]];
    const Vec3 flat = v - v.dot(up) * up;
    if (flat.norm() > 0.3 * v.norm()) toes += flat.normalized();
  }
  Vec3 forward = Vec3::UnitZ() - up.z() * up;
  if (toes.norm() > 0.5)
    forward = toes;
  else if (named_sides)
    forward = (s.p[m.upper_arm[kL]] - s.p[m.upper_arm[kR]]).cross(up);
  if (forward.norm() < 1e-6) forward = up.unitOrthogonal();
  const Vec3 left = up.cross(forward).normalized();
  out.up = up;
  out.forward = left.cross(up).normalized();
}

void mark(HumanoidLabels& out, int j, BodyPart part, Side side) {
  out.part[j] = part;
  out.side[j] = side;
}

// Labels the joints strictly between `from` and its ancestor `to`; the first (nearest `to`) gets
// `first`, the others are links.
void mark_between(const Shape& s, HumanoidLabels& out, int from, int to, BodyPart first, Side side) {
  std::vector<int> path;
  for (int j = s.parent(from); j >= 0 && j != to; j = s.parent(j)) path.push_back(j);
  for (size_t i = 0; i < path.size(); ++i) mark(out, path[i], i + 1 == path.size() ? first : BodyPart::kLink, side);
}

// Everything below a hand or foot: fingers or toes, except tips that only name themselves ends.
// A helper with bones below it (a "HandEnd" that carries the fingers) is a link: locked.
void mark_below(const Shape& s, const std::vector<NameClue>& clues, HumanoidLabels& out, int j, BodyPart part,
                Side side) {
  for (int c : s.children(j)) {
    BodyPart label = part;
    if (clues[c].helper)
      label = s.leaf(c) ? BodyPart::kOther : BodyPart::kLink;
    else if (s.leaf(c) && clues[c].part != part)
      label = BodyPart::kOther;
    mark(out, c, label, side);
    mark_below(s, clues, out, c, part, side);
  }
}

void label(const Shape& s, const std::vector<NameClue>& clues, const Landmarks& m, HumanoidLabels& out) {
  const int n = s.skeleton.joint_count();
  out.part.assign(n, BodyPart::kOther);
  out.side.assign(n, Side::kCenter);
  mark(out, m.hips, BodyPart::kPelvis, Side::kCenter);
  for (int j = m.chest; j != m.hips; j = s.parent(j)) mark(out, j, BodyPart::kSpine, Side::kCenter);
  for (int j = s.parent(m.head); j != m.chest; j = s.parent(j)) mark(out, j, BodyPart::kNeck, Side::kCenter);
  mark(out, m.head, BodyPart::kHead, Side::kCenter);
  const Vec3 left = out.up.cross(out.forward);
  for (int k : {kL, kR}) {
    // Sides by geometry: the names' sides agree on any sane rig, and the topology has no other.
    const Side side = (s.p[m.upper_arm[k]] - s.p[m.chest]).dot(left) > 0 ? Side::kLeft : Side::kRight;
    const Side leg_side = (s.p[m.thigh[k]] - s.p[m.hips]).dot(left) > 0 ? Side::kLeft : Side::kRight;
    mark_between(s, out, m.upper_arm[k], m.chest, BodyPart::kClavicle, side);
    mark(out, m.upper_arm[k], BodyPart::kUpperArm, side);
    mark_between(s, out, m.forearm[k], m.upper_arm[k], BodyPart::kLink, side);
    mark(out, m.forearm[k], BodyPart::kForearm, side);
    mark_between(s, out, m.hand[k], m.forearm[k], BodyPart::kLink, side);
    mark(out, m.hand[k], BodyPart::kHand, side);
    mark_below(s, clues, out, m.hand[k], BodyPart::kFinger, side);
    mark_between(s, out, m.thigh[k], m.hips, BodyPart::kLink, leg_side);
    mark(out, m.thigh[k], BodyPart::kThigh, leg_side);
    mark_between(s, out, m.shin[k], m.thigh[k], BodyPart::kLink, leg_side);
    mark(out, m.shin[k], BodyPart::kShin, leg_side);
    mark_between(s, out, m.foot[k], m.shin[k], BodyPart::kLink, leg_side);
    mark(out, m.foot[k], BodyPart::kFoot, leg_side);
    mark_below(s, clues, out, m.foot[k], BodyPart::kToe, leg_side);
  }
}

}  // namespace

const char* body_part_name(BodyPart part) {
  static const char* const kNames[] = {"other",   "link", "pelvis", "spine", "neck", "head", "clavicle", "upper arm",
                                       "forearm", "hand", "finger", "thigh", "shin", "foot", "toe"};
  return kNames[static_cast<int>(part)];
}

HumanoidLabels recognise_humanoid(const Skeleton& skeleton) {
  HumanoidLabels out;
  out.part.assign(skeleton.joint_count(), BodyPart::kOther);
  out.side.assign(skeleton.joint_count(), Side::kCenter);
  if (skeleton.joint_count() < 10) {
    out.why_not = "too few joints for a humanoid (" + std::to_string(skeleton.joint_count()) + ")";
    return out;
  }
  const Shape shape(skeleton);
  std::vector<std::string> names;
  for (const Joint& j : skeleton.joints()) names.push_back(j.name);
  const std::vector<NameClue> clues = read_joint_names(names);
  Landmarks m;
  const std::string names_say = landmarks_from_names(shape, clues, m);
  bool named = names_say.empty();
  if (named && m.head < 0) {
    // Named limbs but no named head: the joint above the chest toward the top, as the shape finds it.
    Landmarks shaped;
    if (landmarks_from_shape(shape, shaped).empty() && shaped.chest == m.chest) m.head = shaped.head;
    named = m.head >= 0;
  }
  if (!named) {
    m = Landmarks();
    const std::string shape_says = landmarks_from_shape(shape, m);
    if (!shape_says.empty()) {
      out.why_not = shape_says + " (and " + names_say + ")";
      return out;
    }
  }
  body_axes(shape, m, named, out);
  label(shape, clues, m, out);
  out.scheme = named ? naming_scheme(names, clues) : "topology";
  return out;
}

}  // namespace untangle::rig

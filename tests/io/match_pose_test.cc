// check_same_character and match_pose on variants of the bench rig: every kind of difference is
// refused with a message naming the differing file and both values, tolerances hold on both
// sides, and joints without usable names are paired by their order in the skin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <numeric>

#include "glb_edit.h"
#include "io/character.h"
#include "rig/forward_kinematics.h"

namespace untangle::io {
namespace {

using test::bench;
using test::GltfParts;
using test::load_ok;

class SameCharacter : public ::testing::Test {
 protected:
  // The bench rig, edited, written as `name` in the test's directory and loaded.
  Character variant(const std::string& name, const std::function<void(GltfParts&)>& edit) {
    GltfParts parts = GltfParts::read_glb(bench("rig.glb"));
    edit(parts);
    const std::string path = dir_.path + "/" + name;
    parts.write_glb(path);
    return load_ok(path);
  }

  // The message of the refusal; fails the test when `other` is accepted.
  static std::string refusal(const Character& reference, const Character& other) {
    const Status s = check_same_character(reference, other);
    EXPECT_FALSE(s.is_ok()) << other.path << " was taken for " << reference.path;
    EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
    // match_pose refuses with the same words.
    const StatusOr<VecX> q = match_pose(reference, other);
    EXPECT_FALSE(q.is_ok());
    if (!q.is_ok()) EXPECT_EQ(q.status().message(), s.message());
    return s.message();
  }

  test::TempDir dir_{"same-character"};
};

void scale_translation(GltfParts& p, const std::string& node, double factor) {
  p.scale_bone(node, factor);
}

// Tolerance the header promises for two values.
double tolerance(double a, double b) {
  return std::max(kSameCharacterAbsoluteTolerance, kSameCharacterRelativeTolerance * std::max(a, b));
}

void strip_joint_names(GltfParts& p) {
  for (const auto& n : p.json["skins"][0]["joints"]) p.json["nodes"][n.get<int>()].erase("name");
}

// Renumbers the nodes (old node i becomes perm[i]) and every reference to them.
void permute_nodes(GltfParts& p, const std::vector<int>& perm) {
  nlohmann::json nodes = p.json["nodes"];
  for (size_t i = 0; i < perm.size(); ++i) nodes[perm[i]] = p.json["nodes"][i];
  for (auto& node : nodes)
    if (node.contains("children"))
      for (auto& c : node["children"]) c = perm[c.get<int>()];
  p.json["nodes"] = nodes;
  for (auto& skin : p.json["skins"]) {
    for (auto& j : skin["joints"]) j = perm[j.get<int>()];
    if (skin.contains("skeleton")) skin["skeleton"] = perm[skin["skeleton"].get<int>()];
  }
  for (auto& scene : p.json["scenes"])
    for (auto& n : scene["nodes"]) n = perm[n.get<int>()];
}

TEST_F(SameCharacter, BenchPoseIsTheRigsCharacter) {
  EXPECT_TRUE(check_same_character(load_ok(bench("rig.glb")), load_ok(bench("unfold/pose_000.glb"))).is_ok());
}

TEST_F(SameCharacter, BoneLengthBeyondToleranceIsRefusedWithBothLengths) {
  const Character a = load_ok(bench("rig.glb"));
  // LeftHand's translation is the 0.26 m bone from LeftForeArm to LeftHand, named 'LeftForeArm'
  // as build_body names its segment.
  const Character b = variant("long_forearm.glb", [](GltfParts& p) { scale_translation(p, "LeftHand", 0.27 / 0.26); });
  EXPECT_EQ(refusal(a, b), b.path + " is not the same character as " + a.path +
                               ": bone 'LeftForeArm' is 0.260 m long in " + a.path + " and 0.270 m in " + b.path);
  // The file that differs is the one named first, whichever order the files come in.
  EXPECT_EQ(refusal(b, a).rfind(a.path + " is not the same character as " + b.path, 0), 0u);
}

TEST_F(SameCharacter, BoneLengthToleranceIsTheLargerOfAbsoluteAndRelative) {
  const Character a = load_ok(bench("rig.glb"));
  // 0.26 m: 1% (2.6 mm) is larger than 1 mm, so a 2 mm longer bone passes and 4 mm does not.
  const double tol = tolerance(0.26, 0.26);
  ASSERT_GT(tol, kSameCharacterAbsoluteTolerance);
  const Character within = variant("within.glb", [&](GltfParts& p) { scale_translation(p, "LeftHand", (0.26 + 0.7 * tol) / 0.26); });
  EXPECT_TRUE(check_same_character(a, within).is_ok()) << check_same_character(a, within).message();
  const Character beyond = variant("beyond.glb", [&](GltfParts& p) { scale_translation(p, "LeftHand", (0.26 + 1.3 * tol) / 0.26); });
  EXPECT_NE(refusal(a, beyond).find("bone 'LeftForeArm'"), std::string::npos);

  // A 5 cm bone (shortened in both files): 1% is 0.5 mm, so the 1 mm floor decides.
  auto short_spine = [](double extra) {
    // The bench's Spine bone is 0.1 m long.
    return [extra](GltfParts& p) { p.scale_bone("Spine", (0.05 + extra) / 0.1); };
  };
  const Character s = variant("short.glb", short_spine(0.0));
  ASSERT_NEAR(tolerance(0.05, 0.05), kSameCharacterAbsoluteTolerance, 1e-15);
  EXPECT_TRUE(check_same_character(s, variant("short_within.glb", short_spine(0.8e-3))).is_ok());
  const Character beyond_floor = variant("short_beyond.glb", short_spine(1.3e-3));
  EXPECT_NE(refusal(s, beyond_floor).find("bone 'Hips->Spine' is 0.050 m long in " + s.path + " and 0.051 m in " +
                                          beyond_floor.path),
            std::string::npos);
}

TEST_F(SameCharacter, CapsuleRadiusBeyondToleranceIsRefusedWithBothRadii) {
  const Character a = load_ok(bench("rig.glb"));
  // LeftHand's radius is the capsule of bone 'LeftForeArm' (0.040 m): 1 mm is the tolerance there.
  const Character thick = variant("thick.glb", [](GltfParts& p) { p.json["nodes"][p.node("LeftHand")]["extras"]["radius"] = 0.046; });
  EXPECT_EQ(refusal(a, thick), thick.path + " is not the same character as " + a.path +
                                   ": bone 'LeftForeArm' has a capsule of radius 0.040 m in " + a.path +
                                   " and a capsule of radius 0.046 m in " + thick.path);
  const Character close = variant("close.glb", [](GltfParts& p) { p.json["nodes"][p.node("LeftHand")]["extras"]["radius"] = 0.0405; });
  EXPECT_TRUE(check_same_character(a, close).is_ok());
}

TEST_F(SameCharacter, OtherParentIsRefused) {
  const Character a = load_ok(bench("rig.glb"));
  // LeftHand hangs from LeftArm instead of LeftForeArm (same offset, another tree).
  const Character b = variant("reparented.glb", [](GltfParts& p) {
    const int arm = p.node("LeftArm"), fore = p.node("LeftForeArm"), hand = p.node("LeftHand");
    p.json["nodes"][fore].erase("children");
    p.json["nodes"][arm]["children"].push_back(hand);
  });
  EXPECT_EQ(refusal(a, b), b.path + " is not the same character as " + a.path +
                               ": the parent of joint 'LeftHand' is 'LeftForeArm' in " + a.path + " and 'LeftArm' in " +
                               b.path);
}

TEST_F(SameCharacter, MissingOrExtraJointIsRefused) {
  const Character a = load_ok(bench("rig.glb"));
  const Character b = variant("paw.glb", [](GltfParts& p) { p.json["nodes"][p.node("LeftHand")]["name"] = "LeftPaw"; });
  EXPECT_EQ(refusal(a, b), b.path + " is not the same character as " + a.path + ": joint 'LeftHand' of " + a.path +
                               " is missing from " + b.path);
  // A skeleton with one joint more (a second tip under the left hand).
  const Character more = variant("more.glb", [](GltfParts& p) {
    p.json["nodes"].push_back({{"name", "LeftThumb"}, {"translation", {0.05, 0.0, 0.05}}, {"extras", {{"radius", 0.02}}}});
    const int thumb = static_cast<int>(p.json["nodes"].size()) - 1;
    p.json["nodes"][p.node("LeftHand")]["children"].push_back(thumb);
    p.json["skins"][0]["joints"].push_back(thumb);
    // One more inverse bind matrix (identity rotation, at the thumb's rest position).
    std::vector<float> ibm(16, 0.0f);
    ibm[0] = ibm[5] = ibm[10] = ibm[15] = 1.0f;
    const int old = p.json["skins"][0]["inverseBindMatrices"].get<int>();
    std::vector<float> all(16 * p.json["skins"][0]["joints"].size());
    const auto& acc = p.json["accessors"][old];
    const auto& view = p.json["bufferViews"][acc["bufferView"].get<int>()];
    const size_t at = view.value("byteOffset", 0) + acc.value("byteOffset", 0);
    std::memcpy(all.data(), p.bin.data() + at, 16 * sizeof(float) * (all.size() / 16 - 1));
    std::copy(ibm.begin(), ibm.end(), all.end() - 16);
    p.json["skins"][0]["inverseBindMatrices"] = p.add_float_accessor(all, "MAT4");
  });
  EXPECT_EQ(refusal(a, more), more.path + " is not the same character as " + a.path + ": it has a joint 'LeftThumb' that " +
                                  a.path + " does not have");
}

TEST_F(SameCharacter, UnnamedJointsArePairedByTheirOrderInTheSkin) {
  const Character named = load_ok(bench("rig.glb"));
  const Character a = variant("unnamed.glb", strip_joint_names);
  ASSERT_TRUE(a.skeleton.joint(a.skeleton.find("node8")).offset.isApprox(Vec3(0.26, 0, 0)));  // LeftHand
  // The same character with its nodes renumbered: the loader's names ("node<N>") and the
  // skeleton's tree order both change, only the skin's order stays.
  std::vector<int> perm(23);
  std::iota(perm.begin(), perm.end(), 0);
  std::reverse(perm.begin() + 1, perm.begin() + 22);  // joints 1..21 in reverse, root and mesh in place
  const Quat bend(Eigen::AngleAxisd(1.1, Vec3::UnitZ()));
  const Character b = variant("unnamed_renumbered.glb", [&](GltfParts& p) {
    p.json["nodes"][p.node("LeftForeArm")]["rotation"] = {bend.x(), bend.y(), bend.z(), bend.w()};
    strip_joint_names(p);
    permute_nodes(p, perm);
  });
  // The names now point at other joints: by name, b's "node8" would be a's node 14 (LeftUpLeg).
  ASSERT_FALSE(b.skeleton.joint(b.skeleton.find("node8")).offset.isApprox(Vec3(0.26, 0, 0)));
  EXPECT_TRUE(check_same_character(a, b).is_ok()) << check_same_character(a, b).message();
  EXPECT_TRUE(check_same_character(named, b).is_ok()) << "a named file against an unnamed one: by order too";
  StatusOr<VecX> q = match_pose(a, b);
  ASSERT_TRUE(q.is_ok()) << q.status().message();
  // Every joint lands where b's file puts the joint of the same skin entry (old node n is b's node perm[n]).
  const std::vector<Vec3> pa = rig::joint_positions(a.skeleton, *q), pb = rig::joint_positions(b.skeleton, b.pose);
  for (int j = 0; j < a.skeleton.joint_count(); ++j) {
    const auto it = std::find(b.joint_nodes.begin(), b.joint_nodes.end(), perm[a.joint_nodes[j]]);
    ASSERT_NE(it, b.joint_nodes.end());
    EXPECT_LT((pa[j] - pb[it - b.joint_nodes.begin()]).norm(), 1e-6) << a.skeleton.joint(j).name;
  }
  EXPECT_GT((pa[a.skeleton.find("node9")] - rig::joint_positions(a.skeleton, a.pose)[a.skeleton.find("node9")]).norm(), 0.1)
      << "the bend reached the left hand's tip";

  // And a difference between unnamed files names the bone by the skin joints it runs between.
  const Character longer = variant("unnamed_long.glb", [&](GltfParts& p) {
    scale_translation(p, "LeftHand", 0.27 / 0.26);
    strip_joint_names(p);
    permute_nodes(p, perm);
  });
  EXPECT_EQ(refusal(a, longer), longer.path + " is not the same character as " + a.path + ": bone 'node7' of " + a.path +
                                    " (skin joints 7 to 8) is 0.260 m long in " + a.path + " and 0.270 m in " + longer.path);
}

TEST_F(SameCharacter, RepeatedNamesArePairedByOrderAndOrderDifferencesAreRefused) {
  auto all_bone = [](GltfParts& p) {
    for (const auto& n : p.json["skins"][0]["joints"]) p.json["nodes"][n.get<int>()]["name"] = "Bone";
  };
  const Character a = variant("bones.glb", all_bone);
  EXPECT_TRUE(check_same_character(a, variant("bones_again.glb", all_bone)).is_ok());
  // Skin entries 6 (LeftArm) and 7 (LeftForeArm) swapped: entry 7 now hangs from Chest.
  const Character swapped = variant("bones_swapped.glb", [&](GltfParts& p) {
    all_bone(p);
    auto& joints = p.json["skins"][0]["joints"];
    std::swap(joints[6], joints[7]);
  });
  const std::string m = refusal(a, swapped);
  EXPECT_EQ(m.rfind(swapped.path + " is not the same character as " + a.path + ": the parent of skin joint ", 0), 0u) << m;
  EXPECT_NE(m.find("matched by their order in the skin"), std::string::npos) << m;
}

}  // namespace
}  // namespace untangle::io

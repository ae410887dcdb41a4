// Characters shaped as Mixamo and Blender write them, made from the default character by the io
// writer's style options: `mixamorig:` names under a 0.01-scaled armature, or a Z-up turn above
// the skeleton; bone-aligned rest frames; a hand with finger bones; no capsule extras. The
// loader must give the same skeleton in metres, fit capsules from the skin, skip the tiny finger
// bones, and carry any pose over unchanged.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/character.h"
#include "io/character_write.h"
#include "mesh/capsule_fit.h"
#include "mesh/default_character.h"
#include "rig/body.h"
#include "rig/forward_kinematics.h"
#include "solver/unfold.h"

namespace untangle {
namespace {

namespace fs = std::filesystem;

// The default character plus three two-link fingers at the left hand's tip (no skin of their own,
// each link under 2% of the body's height, as finger bones are).
mesh::CharacterModel with_fingers() {
  mesh::CharacterModel m = mesh::make_default_character();
  const int hand = [&] {
    for (size_t j = 0; j < m.joints.size(); ++j)
      if (m.joints[j].name == "LeftHandEnd") return static_cast<int>(j);
    return -1;
  }();
  for (int f = 0; f < 3; ++f) {
    rig::Joint a;
    a.name = "LeftFinger" + std::to_string(f) + "_1";
    a.parent = hand;
    a.offset = Vec3(0.025, 0.0, 0.015 * (f - 1));
    m.joints.push_back(a);
    rig::Joint b;
    b.name = "LeftFinger" + std::to_string(f) + "_2";
    b.parent = static_cast<int>(m.joints.size()) - 1;
    b.offset = Vec3(0.02, 0.0, 0.0);
    m.joints.push_back(b);
  }
  return m;
}

struct Shaped {
  const char* name;
  io::WriteStyle style;
};

std::vector<Shaped> shapes() {
  io::WriteStyle mixamo;
  mixamo.prefix = "mixamorig:";
  mixamo.bone_aligned = true;
  mixamo.radius_extras = mixamo.limit_extras = false;
  mixamo.armature = true;
  mixamo.armature_scale = 0.01;
  io::WriteStyle blender = mixamo;
  blender.prefix = "";
  blender.armature_scale = 1.0;
  blender.armature_rotation = Quat(Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()));  // Z-up data turned to Y-up
  return {{"mixamo", mixamo}, {"blender", blender}};
}

std::string strip(const std::string& name) {
  const std::string prefix = "mixamorig:";
  return name.rfind(prefix, 0) == 0 ? name.substr(prefix.size()) : name;
}

class ShapedCharacter : public ::testing::TestWithParam<int> {};

TEST_P(ShapedCharacter, LoadsAsTheSameSkeletonWithFittedCapsules) {
  const Shaped shaped = shapes()[GetParam()];
  const fs::path dir = fs::temp_directory_path() / ("untangle_shaped_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string file = (dir / (std::string(shaped.name) + ".glb")).string();
  const mesh::CharacterModel model = with_fingers();
  ASSERT_TRUE(io::save_character_model(model, file, shaped.style).is_ok());
  auto loaded = io::load_character(file);
  ASSERT_TRUE(loaded.is_ok()) << loaded.status().message();
  auto reference = io::load_character(std::string(UNTANGLE_SOURCE_DIR) + "/assets/character.glb");
  ASSERT_TRUE(reference.is_ok());
  const rig::Skeleton& s = loaded->skeleton;
  const rig::Skeleton& r = reference->skeleton;
  // The finger bones move no skin (they have none of their own here): helpers, left out of the
  // skeleton, and said so.
  ASSERT_EQ(s.joint_count(), r.joint_count());
  bool fingers_noted = false;
  for (const std::string& note : loaded->notes)
    fingers_noted = fingers_noted || (note.find("left out of the skeleton") != std::string::npos &&
                                      note.find("LeftFinger2_1") != std::string::npos);
  EXPECT_TRUE(fingers_noted);

  // Same joints in metres, in the same world places.
  const std::vector<Vec3> ps = rig::joint_positions(s, rig::rest_pose(s)), pr = rig::joint_positions(r, rig::rest_pose(r));
  for (int j = 0; j < r.joint_count(); ++j) {
    const int k = [&] {
      for (int i = 0; i < s.joint_count(); ++i)
        if (strip(s.joint(i).name) == r.joint(j).name) return i;
      return -1;
    }();
    ASSERT_GE(k, 0) << r.joint(j).name;
    EXPECT_LT((ps[k] - pr[j]).norm(), 1e-5) << shaped.name << " " << r.joint(j).name;
  }

  // Capsules fitted from the skin, near the radii the surface was built from.
  const rig::Body body = rig::build_body(s);
  int fitted = 0;
  for (const rig::Segment& seg : body.segments) {
    if (seg.child < 0) {
      EXPECT_TRUE(loaded->tip_fitted[seg.joint]) << seg.name;
      continue;
    }
    EXPECT_TRUE(loaded->radius_fitted[seg.child]);
    const int j = r.find(strip(s.joint(seg.child).name));
    ASSERT_GE(j, 0);
    // The neck is buried in the chest and head: it is not compared.
    if (strip(s.joint(seg.child).name) != "Neck") {
      EXPECT_NEAR(seg.radius, r.joint(j).radius, 0.5 * r.joint(j).radius) << shaped.name << " " << seg.name;
      ++fitted;
    }
  }
  EXPECT_GE(fitted, 14);

  // A pose carried over by world rotations puts every joint where the default character has it.
  auto pose = io::load_character(std::string(UNTANGLE_SOURCE_DIR) + "/assets/poses/legs_crossed.glb");
  ASSERT_TRUE(pose.is_ok());
  rig::JointFrames fr, rest;
  rig::forward_kinematics(r, pose->pose, fr);
  rig::forward_kinematics(s, rig::rest_pose(s), rest);
  std::vector<Mat3> world(s.joint_count());
  VecX q = rig::rest_pose(s);
  for (int i = 0; i < s.joint_count(); ++i) {
    const int j = r.find(strip(s.joint(i).name));
    world[i] = j >= 0 ? Mat3(fr.rotation[j] * rest.rotation[i])
                      : Mat3(world[s.joint(i).parent] * rest.rotation[s.joint(i).parent].transpose() * rest.rotation[i]);
    const Mat3 parent = s.joint(i).parent < 0 ? s.root_frame().linear() : world[s.joint(i).parent];
    q.segment<3>(3 * i) = rig::coordinates_from_local_rotation(s.joint(i), Quat(parent.transpose() * world[i]));
  }
  const std::vector<Vec3> posed_s = rig::joint_positions(s, q), posed_r = rig::joint_positions(r, pose->pose);
  for (int i = 0; i < s.joint_count(); ++i) {
    const int j = r.find(strip(s.joint(i).name));
    if (j >= 0) EXPECT_LT((posed_s[i] - posed_r[j]).norm(), 1e-6) << shaped.name << " " << r.joint(j).name;
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(MixamoAndBlender, ShapedCharacter, ::testing::Values(0, 1));

// Every benchmark pose unfolds the same on the default character and on it written the way Mixamo
// and Blender write armatures (prefixed names, a scaled or turned armature node above the root),
// with its capsule and limit extras kept so that the solver sees the same problem: the folding of
// the armature into the root frame must change nothing but the names.
TEST(ShapedCharacter, BenchPosesUnfoldIdenticallyUnderPrefixesAndArmatureNodes) {
  const fs::path dir = fs::temp_directory_path() / ("untangle_shaped_unfold_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto reference = io::load_character(std::string(UNTANGLE_SOURCE_DIR) + "/assets/character.glb");
  ASSERT_TRUE(reference.is_ok());
  const rig::Skeleton& r = reference->skeleton;
  const rig::Body body_r = rig::build_body(r);
  for (Shaped shaped : shapes()) {
    shaped.style.bone_aligned = false;
    shaped.style.radius_extras = shaped.style.limit_extras = true;
    const std::string file = (dir / (std::string(shaped.name) + ".glb")).string();
    ASSERT_TRUE(io::save_character_model(mesh::make_default_character(), file, shaped.style).is_ok());
    auto loaded = io::load_character(file);
    ASSERT_TRUE(loaded.is_ok()) << loaded.status().message();
    const rig::Skeleton& s = loaded->skeleton;
    const rig::Body body_s = rig::build_body(s);
    ASSERT_EQ(body_s.pairs.size(), body_r.pairs.size());
    std::vector<int> to_r(s.joint_count());
    for (int i = 0; i < s.joint_count(); ++i) to_r[i] = r.find(strip(s.joint(i).name));
    for (int c = 0; c < 12; ++c) {
      char name[64];
      std::snprintf(name, sizeof name, "/unfold/pose_%03d.glb", c);
      auto bench = io::load_character(std::string(UNTANGLE_BENCH_DIR) + name);
      ASSERT_TRUE(bench.is_ok());
      auto q_r = io::match_pose(*reference, *bench);
      ASSERT_TRUE(q_r.is_ok()) << q_r.status().message();
      VecX q_s(s.coordinate_count());
      for (int i = 0; i < s.joint_count(); ++i) q_s.segment<3>(3 * i) = q_r->segment<3>(3 * to_r[i]);
      q_s.head<3>().setZero();  // the root's own rotation stays in its rest frame
      const solver::UnfoldResult a = solver::unfold(r, body_r, *q_r);
      const solver::UnfoldResult b = solver::unfold(s, body_s, q_s);
      ASSERT_EQ(a.path.size(), b.path.size()) << shaped.name << " pose " << c;
      double worst = 0.0;
      for (size_t k = 0; k < a.path.size(); ++k) {
        const std::vector<Vec3> pa = rig::joint_positions(r, a.path[k]), pb = rig::joint_positions(s, b.path[k]);
        for (int i = 0; i < s.joint_count(); ++i) worst = std::max(worst, (pb[i] - pa[to_r[i]]).norm());
      }
      EXPECT_LT(worst, 1e-6) << shaped.name << " pose " << c;
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace untangle

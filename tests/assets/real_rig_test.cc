// Characters as real exporters write them (tests/support/real_rigs.h): every shape loads into a
// body of capsules that covers its skin, whatever the file's layout and whatever pose it is in.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "io/character.h"
#include "io/glb_edit.h"
#include "rig/body.h"
#include "rig/skin_coverage.h"
#include "solver/energy.h"
#include "support/real_rigs.h"
#include "support/validator_run.h"

namespace untangle {
namespace {

struct Case {
  testing::ExporterStyle exporter;
  testing::RealRigShape shape;
  std::string shape_name;
};

std::vector<Case> cases() {
  testing::RealRigShape fingers;
  fingers.fingers = true;
  testing::RealRigShape cartoon;
  cartoon.cartoon_head = true;
  cartoon.end_bones = false;
  std::vector<Case> out;
  for (const auto& e : testing::exporter_styles()) {
    out.push_back({e, fingers, "fingers"});
    out.push_back({e, cartoon, "cartoon_no_ends"});
  }
  return out;
}

class RealRig : public ::testing::TestWithParam<int> {};

TEST_P(RealRig, CapsulesCoverTheSkin) {
  const Case c = cases()[GetParam()];
  const test::TempDir dir("real_rig");
  const std::string file = testing::write_rig(testing::real_rig_model(c.shape), c.exporter.style, dir.path,
                                              c.exporter.name + "_" + c.shape_name);
  const io::Character ch = test::load_ok(file);
  const rig::Body body = rig::build_body(ch.skeleton);
  const rig::SkinCoverage cover = rig::skin_coverage(ch.skeleton, body, ch.skin);
  const solver::EnergySample e = solver::RepulsiveEnergy(ch.skeleton, body).evaluate(ch.pose);
  std::printf("%s/%s: %d joints, %zu capsules, %zu pairs, outside %.2f%%, median %.1f mm, energy %.1f, clearance %.1f mm\n",
              c.exporter.name.c_str(), c.shape_name.c_str(), ch.skeleton.joint_count(), body.segments.size(),
              body.pairs.size(), 100 * cover.outside_fraction, 1000 * cover.median_distance, e.energy,
              1000 * e.min_clearance);
  EXPECT_GE(body.segments.size(), 15u);
  EXPECT_LE(cover.outside_fraction, 0.05);
  EXPECT_GT(e.min_clearance, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Exporters, RealRig, ::testing::Range(0, static_cast<int>(cases().size())),
                         [](const ::testing::TestParamInfo<int>& info) {
                           const Case c = cases()[info.param];
                           return c.exporter.name + "_" + c.shape_name;
                         });

}  // namespace
}  // namespace untangle

namespace untangle {
namespace {

// Every layout as written is valid glTF: no validator error (its warnings are the layouts' own,
// such as a skinned mesh under the armature). The IK rig's skin named its control bone as its
// skeleton root while its IK targets hung beside it, which the validator calls an error.
class RealRigFiles : public ::testing::TestWithParam<int> {};

TEST_P(RealRigFiles, PassTheKhronosValidator) {
  if (!test::validator_ready()) GTEST_SKIP() << "node or gltf-validator missing: run third_party/install-deps.sh";
  const testing::ExporterStyle e = testing::exporter_styles()[GetParam()];
  test::TempDir dir("real_rig_valid");
  const std::string file = testing::write_rig(testing::fingered_rig_model(), e.style, dir.path, e.name);
  const std::string report = test::validator_report(file);
  EXPECT_NE(report.find(" 0 errors,"), std::string::npos) << e.name << ": " << report;
}

INSTANTIATE_TEST_SUITE_P(Exporters, RealRigFiles,
                         ::testing::Range(0, static_cast<int>(testing::exporter_styles().size())),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return testing::exporter_styles()[info.param].name;
                         });

// The same character read from a pose file whose root has turned and moved (as every frame of an
// animation has it): its capsules are a property of the character, not of the pose.
class RealRigCapsules : public ::testing::TestWithParam<int> {};

TEST_P(RealRigCapsules, DoNotDependOnWhereTheRootIs) {
  const testing::ExporterStyle e = testing::exporter_styles()[GetParam()];
  const test::TempDir dir("root_moved");
  const std::string file = testing::write_rig(testing::fingered_rig_model(), e.style, dir.path, "rig");
  test::GltfParts parts = test::GltfParts::read_glb(file);
  auto& hips = parts.json["nodes"][testing::root_node_index(e.style)];
  const Quat turn(Eigen::AngleAxisd(20.0 * kDegToRad, Vec3(0.3, 1.0, 0.2).normalized()));
  Quat rotation = Quat::Identity();
  if (hips.contains("rotation"))
    rotation = Quat(hips["rotation"][3].get<double>(), hips["rotation"][0].get<double>(), hips["rotation"][1].get<double>(),
                    hips["rotation"][2].get<double>());
  const Quat moved = (turn * rotation).normalized();
  hips["rotation"] = {moved.x(), moved.y(), moved.z(), moved.w()};
  for (int a = 0; a < 3; ++a) hips["translation"][a] = hips["translation"][a].get<double>() + 25.0 * (a + 1);
  parts.write_glb(dir.path + "/moved.glb");

  const io::Character a = test::load_ok(file), b = test::load_ok(dir.path + "/moved.glb");
  EXPECT_GT((a.pose - b.pose).cwiseAbs().maxCoeff() + (a.skeleton.joint(0).rest.coeffs() - b.skeleton.joint(0).rest.coeffs()).norm(), 0.1);
  const rig::Body ba = rig::build_body(a.skeleton), bb = rig::build_body(b.skeleton);
  ASSERT_EQ(ba.segments.size(), bb.segments.size());
  ASSERT_GE(ba.segments.size(), 15u);
  for (size_t s = 0; s < ba.segments.size(); ++s) {
    EXPECT_EQ(ba.segments[s].name, bb.segments[s].name);
    EXPECT_NEAR(ba.segments[s].radius, bb.segments[s].radius, 1e-6) << ba.segments[s].name;
    EXPECT_LT((ba.segments[s].end - bb.segments[s].end).norm(), 1e-6) << ba.segments[s].name;
  }
  EXPECT_EQ(ba.pairs.size(), bb.pairs.size());
}

INSTANTIATE_TEST_SUITE_P(Exporters, RealRigCapsules, ::testing::Range(0, static_cast<int>(testing::exporter_styles().size())),
                         [](const ::testing::TestParamInfo<int>& info) { return testing::exporter_styles()[info.param].name; });

}  // namespace
}  // namespace untangle

namespace untangle {
namespace {

// The same character in every exporter's layout has the same capsules as in the plainest one
// (COLLADA2GLTF's: one skin, identity frames): radii are fitted from the skin, so they must not
// depend on how the file cuts it into meshes (Ready Player Me repeats the vertices along every cut,
// which made thin fingers look well supported: 34 capsules there against 31), nor on frames, names
// or scale.
class RealRigLayouts : public ::testing::TestWithParam<int> {};

TEST_P(RealRigLayouts, GiveTheSameCapsules) {
  const testing::ExporterStyle e = testing::exporter_styles()[GetParam()];
  const test::TempDir dir("layouts");
  const mesh::CharacterModel model = testing::fingered_rig_model();
  const io::Character plain = test::load_ok(testing::write_rig(model, testing::collada2gltf_style(), dir.path, "plain"));
  const io::Character other = test::load_ok(testing::write_rig(model, e.style, dir.path, e.name));
  EXPECT_EQ(other.skin.positions.size(), plain.skin.positions.size()) << "skin vertices";
  // Segments named in the model's terms: layouts name (and, with helper bones, number) joints apart.
  auto radii = [&](const io::Character& ch, const io::WriteStyle& style) {
    std::map<std::string, std::string> model_name;
    for (const rig::Joint& j : model.joints) model_name[testing::loaded_name(model, style, j.name)] = j.name;
    auto named = [&](int joint) {
      const std::string& n = ch.skeleton.joint(joint).name;
      return model_name.count(n) ? model_name[n] : n;
    };
    std::map<std::string, double> out;
    for (const rig::Segment& s : rig::build_body(ch.skeleton).segments)
      out[named(s.joint) + (s.child < 0 ? " tip" : "->" + named(s.child))] = s.radius;
    return out;
  };
  const std::map<std::string, double> a = radii(plain, testing::collada2gltf_style()), b = radii(other, e.style);
  EXPECT_EQ(b.size(), a.size());
  for (const auto& [name, radius] : a) {
    ASSERT_TRUE(b.count(name)) << name << " has no capsule in " << e.name << "'s layout";
    EXPECT_NEAR(b.at(name), radius, 1e-6) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Exporters, RealRigLayouts, ::testing::Range(0, static_cast<int>(testing::exporter_styles().size())),
                         [](const ::testing::TestParamInfo<int>& info) { return testing::exporter_styles()[info.param].name; });

}  // namespace
}  // namespace untangle

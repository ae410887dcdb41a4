// Characters as real exporters write them (tests/support/real_rigs.h): every shape loads into a
// body of capsules that covers its skin, whatever the file's layout and whatever pose it is in.
#include <gtest/gtest.h>

#include <cstdio>

#include "io/character.h"
#include "io/glb_edit.h"
#include "rig/body.h"
#include "rig/skin_coverage.h"
#include "solver/energy.h"
#include "support/real_rigs.h"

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
  for (const auto& s : body.segments) std::printf("   %s r=%.1f mm\n", s.name.c_str(), 1000 * s.radius);
  for (const auto& n : ch.notes) std::printf("   note: %s\n", n.c_str());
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

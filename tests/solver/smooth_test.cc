#include "solver/smooth.h"

#include <gtest/gtest.h>

#include <random>

#include "io/character.h"
#include "solver/certify.h"
#include "solver/interpolate.h"
#include "solver/path_metrics.h"
#include "solver/unfold.h"
#include "support/test_rig.h"

namespace untangle::solver {
namespace {

TEST(Smooth, SmoothedPathStaysCertifiedEndsOnTheSamePosesAndIsNoLonger) {
  const rig::Skeleton skeleton = testing::make_humanoid();
  const rig::Body body = rig::build_body(skeleton);
  std::mt19937 rng(15);
  const VecX a = testing::random_clear_pose(skeleton, body, rng);
  const VecX b = testing::random_clear_pose(skeleton, body, rng);
  const InterpolateResult raw = interpolate(skeleton, body, a, b);
  ASSERT_TRUE(raw.success);
  const std::vector<VecX> smooth = smooth_path(skeleton, body, raw.path, 0.05);
  EXPECT_TRUE((smooth.front().array() == a.array()).all());
  EXPECT_TRUE((smooth.back().array() == b.array()).all());
  EXPECT_TRUE(check_path(skeleton, body, smooth).intersection_free);
  EXPECT_LE(measure_path(skeleton, smooth).length, measure_path(skeleton, raw.path).length + 1e-9);
  for (size_t k = 1; k < smooth.size(); ++k) EXPECT_LT((smooth[k] - smooth[k - 1]).norm(), 0.2);
}

// Every way the corner relaxation ends certifies the steps it moved: it used to stop, once no corner
// was left above the threshold or the corners stopped coming down, without certifying them, and
// bench unfold 07's smoothed walk then went 6.7 mm into the body.
TEST(Smooth, EverySmoothedBenchUnfoldIsCertified) {
  const StatusOr<io::Character> rig_file = io::load_character(UNTANGLE_BENCH_DIR "/rig.glb");
  ASSERT_TRUE(rig_file.is_ok()) << rig_file.status().message();
  const rig::Skeleton& skeleton = rig_file->skeleton;
  const rig::Body body = rig::build_body(skeleton);
  for (int i = 0; i < 12; ++i) {
    const std::string file = UNTANGLE_BENCH_DIR "/unfold/pose_0" + std::string(i < 10 ? "0" : "") + std::to_string(i) + ".glb";
    const StatusOr<io::Character> posed = io::load_character(file);
    ASSERT_TRUE(posed.is_ok()) << posed.status().message();
    const UnfoldResult raw = unfold(skeleton, body, *io::match_pose(*rig_file, *posed));
    ASSERT_GT(raw.path.size(), 2u) << file;
    const std::vector<VecX> smooth = smooth_path(skeleton, body, raw.path, 1.5 / 30.0);
    const MotionCheck check = check_path(skeleton, body, smooth);
    EXPECT_TRUE(check.intersection_free) << file << ": " << check.min_clearance * 1000.0 << " mm at frame "
                                         << check.first_contact_time;
  }
}

// Both feet pinned: the smoothed frames keep the feet where the raw path kept them (within 1 mm, or
// the raw path's own drift), stay certified, and turn less sharply than the raw path resampled.
TEST(Smooth, PinnedRunsAreSmoothedWithThePinsHeld) {
  const rig::Skeleton skeleton = testing::make_humanoid();
  const rig::Body body = rig::build_body(skeleton);
  std::mt19937 rng(7);
  const VecX start = testing::random_clear_pose(skeleton, body, rng, 0.005, 1.0);
  const std::vector<Vec3> at = rig::joint_positions(skeleton, start);
  UnfoldOptions options;
  for (const char* foot : {"LeftFoot", "RightFoot"}) options.pins.push_back({skeleton.find(foot), at[skeleton.find(foot)]});
  const UnfoldResult raw = unfold(skeleton, body, start, options);
  ASSERT_GT(raw.path.size(), 10u);
  auto worst_drift = [&](const std::vector<VecX>& path) {
    double worst = 0.0;
    for (const VecX& q : path) {
      const std::vector<Vec3> p = rig::joint_positions(skeleton, q);
      for (const rig::Pin& pin : options.pins) worst = std::max(worst, (p[pin.joint] - pin.target).norm());
    }
    return worst;
  };
  SmoothOptions smoothing;
  smoothing.pins = options.pins;
  const std::vector<VecX> smooth = smooth_path(skeleton, body, raw.path, 0.05, smoothing);
  const std::vector<VecX> plain = resample_path(raw.path, frames_for_spacing(raw.path, 0.05));
  EXPECT_LE(worst_drift(smooth), std::max(1e-3, worst_drift(raw.path)) + 1e-9);
  EXPECT_TRUE(check_path(skeleton, body, smooth).intersection_free);
  EXPECT_LT(measure_path(skeleton, smooth).sharpest_corner, measure_path(skeleton, plain).sharpest_corner);
  // Without the pins the same smoothing walks the feet away: the pins are what holds them.
  EXPECT_GT(worst_drift(smooth_path(skeleton, body, raw.path, 0.05)), 2e-3);
}

TEST(Smooth, ResampleSpacesPosesEvenlyAndKeepsTheEnds) {
  const std::vector<VecX> path = {VecX::Zero(2), (VecX(2) << 1, 0).finished(), (VecX(2) << 1, 3).finished()};
  const std::vector<VecX> r = resample_path(path, 5);
  ASSERT_EQ(r.size(), 5u);
  for (size_t k = 1; k < r.size(); ++k) EXPECT_NEAR((r[k] - r[k - 1]).lpNorm<1>(), 1.0, 1e-12);
  EXPECT_TRUE((r.back().array() == path.back().array()).all());
  EXPECT_EQ(frames_for_spacing(path, 0.5), 9);
}

}  // namespace
}  // namespace untangle::solver

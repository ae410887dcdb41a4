// The smoothness measure (solver/clip_smoothness.h): a slerp turns only where it starts and stops,
// the figures do not depend on where the keys lie, a sway reverses twice a period while a wobble
// reverses at every key, and a pop is a corner as large as the jump in speed.
#include "solver/clip_smoothness.h"

#include <gtest/gtest.h>

#include <cmath>

namespace untangle::solver {
namespace {

constexpr double kAngle = 1.2;  // radians the joint turns over the slerp's second
constexpr double kFps = 30.0;

Quat about_x(double radians) { return Quat(Eigen::AngleAxisd(radians, Vec3::UnitX())); }

// One joint keyed at `times` with the angle f(t) about x.
template <typename F>
rig::KeyedMotion keyed(const std::vector<double>& times, F angle) {
  rig::KeyedMotion m;
  for (const double t : times) {
    m.times.push_back(t);
    m.rotation.push_back({about_x(angle(t))});
  }
  return m;
}

std::vector<double> frames(double seconds) {
  std::vector<double> t;
  for (int i = 0; i <= static_cast<int>(std::lround(seconds * kFps)); ++i) t.push_back(i / kFps);
  return t;
}

TEST(ClipSmoothness, ASlerpTurnsOnlyWhereItStartsAndStops) {
  const rig::KeyedMotion slerp = keyed({0.0, 1.0}, [](double t) { return kAngle * t; });
  const ClipSmoothness inside = measure_smoothness(slerp, 0.25, 0.75);
  EXPECT_LT(inside.sharpest_corner, 1e-9);
  EXPECT_EQ(inside.jitter, 0);
  // Held before and after: the speed jumps from 0 to kAngle rad/s and back, once each way.
  const ClipSmoothness whole = measure_smoothness(slerp, 0.0, 1.0);
  EXPECT_NEAR(whole.sharpest_corner, kAngle, 1e-6);
  EXPECT_EQ(whole.jitter, 1);
}

TEST(ClipSmoothness, WhereTheKeysLieDoesNotChangeTheFigures) {
  auto angle = [](double t) { return kAngle * t; };
  const rig::KeyedMotion sparse = keyed({0.0, 1.0}, angle), dense = keyed({0.0, 0.37, 0.5, 0.81, 1.0}, angle);
  const ClipSmoothness a = measure_smoothness(sparse, 0.0, 1.0), b = measure_smoothness(dense, 0.0, 1.0);
  EXPECT_NEAR(a.sharpest_corner, b.sharpest_corner, 1e-9);
  EXPECT_EQ(a.jitter, b.jitter);
}

TEST(ClipSmoothness, AWobbleIsJitterASwayIsNot) {
  const double pi = 3.14159265358979323846;
  constexpr double kWobble = 0.005;  // radians (0.3 degrees), alternating from key to key
  auto sway = [&](double t) { return 0.3 * std::sin(2 * pi * t); };
  const rig::KeyedMotion smooth = keyed(frames(2.0), sway);
  const rig::KeyedMotion wobbly = keyed(frames(2.0), [&](double t) {
    return sway(t) + ((std::lround(t * kFps) % 2) ? kWobble : -kWobble);
  });
  // Inside the clip (its start and stop are corners of their own).
  const double ta = 0.1, tb = 1.9;
  const ClipSmoothness s = measure_smoothness(smooth, ta, tb), w = measure_smoothness(wobbly, ta, tb);
  EXPECT_LE(s.jitter, 4) << "the sway reverses twice a period";
  const int keys_inside = static_cast<int>((tb - ta) * kFps);
  EXPECT_GE(w.jitter, keys_inside - 2) << "the wobble reverses at every key";
  // The wobble's velocity swings by 2 kWobble a key interval each way, and back at the next key.
  // The sway's strays only as its own curve does: at its fastest, 0.3 w (1 - cos(w / 24)) within
  // half a window either side (w = 2 pi), twice that with the keys' corners.
  EXPECT_GT(w.back_and_forth, 0.9 * 4 * kWobble * kFps) << "the wobble takes back each key's turn at the next";
  const double sway_strays = 0.3 * 2 * pi * (1.0 - std::cos(2 * pi * 0.5 * kBackAndForthWindow));
  EXPECT_LT(s.back_and_forth, 2.0 * sway_strays);
  // Each key of the wobble turns its velocity by 4 kWobble per key interval.
  EXPECT_GT(w.sharpest_corner, s.sharpest_corner + 0.9 * 4 * kWobble * kFps);
}

// A limb that checks for 60 ms and goes on is a back-and-forth as large as its speed; one that
// stops and stays still for half a second before going on is not, though both reverse once.
TEST(ClipSmoothness, AHitchIsABackAndForthAStopIsNot) {
  constexpr double kSpeed = 3.0;  // rad/s
  auto stopping = [&](double stop, double rest) {
    return keyed({0.0, stop, stop + rest, 1.0 + rest}, [=](double t) {
      return kSpeed * (t <= stop ? t : t <= stop + rest ? stop : t - rest);
    });
  };
  const ClipSmoothness hitch = measure_smoothness(stopping(0.5, 0.06), 0.2, 0.9);
  const ClipSmoothness stop = measure_smoothness(stopping(0.5, 0.5), 0.2, 1.3);
  EXPECT_EQ(hitch.jitter, 1);
  EXPECT_EQ(stop.jitter, 1);
  EXPECT_NEAR(hitch.back_and_forth, kSpeed, 1e-6);
  EXPECT_LT(stop.back_and_forth, 1e-9);
  EXPECT_NEAR(stop.sharpest_corner, kSpeed, 1e-6) << "the corner sees both alike";
}

// Keys about as dense as the samples (a route keyed every 8 ms): a key off the line falls between
// other samples as the grid moves, and one grid alone read its back-and-forth as 0.09-0.18 rad/s
// and its corner as 0.18-0.36 by the grid's phase. Read at kGridPhases phases, within 12% and 18%.
TEST(ClipSmoothness, WhereTheGridFallsAmongDenseKeysHardlyMovesTheFigures) {
  constexpr double kKeyRate = 123.0, kKink = 0.0015;  // keys a second; radians, alternating from key to key
  std::vector<double> times;
  for (int i = 0; i <= 123; ++i) times.push_back(i / kKeyRate);
  const rig::KeyedMotion route = keyed(times, [&](double t) {
    return kAngle * t + (std::lround(t * kKeyRate) == 61 ? kKink : 0.0);  // one key off the line
  });
  const double h = 1.0 / kSmoothnessRate;
  double least_bf = 1e9, most_bf = 0.0, least_corner = 1e9, most_corner = 0.0;
  for (int shift = 0; shift < 8; ++shift) {
    const ClipSmoothness m = measure_smoothness(route, 0.3 + shift * h / 8, 0.7 + shift * h / 8);
    least_bf = std::min(least_bf, m.back_and_forth);
    most_bf = std::max(most_bf, m.back_and_forth);
    least_corner = std::min(least_corner, m.sharpest_corner);
    most_corner = std::max(most_corner, m.sharpest_corner);
  }
  EXPECT_GT(least_bf, 0.0) << "every grid sees the kink";
  EXPECT_LT(most_bf, 1.25 * least_bf);
  EXPECT_LT(most_corner, 1.25 * least_corner);
}

// Back-and-forth is the part of a change of velocity that the next one takes back: a limb whose
// velocity changes by a at one key and by c at the next, 95 degrees from a, takes back almost none
// of the first change, though the two point more than 90 degrees apart.
TEST(ClipSmoothness, TurningAsideIsNoBackAndForth) {
  constexpr double kSpeed = 2.0;  // rad/s
  const double turn = 95.0 * 3.14159265358979323846 / 180.0;
  // Piecewise constant velocities in the joint's frame: v0 until 0.5, v0 + a until 0.55, then v0 + a + c.
  const Vec3 v0(kSpeed, 0.0, 0.0), a(0.0, kSpeed, 0.0), c = kSpeed * Vec3(0.0, std::cos(turn), std::sin(turn));
  const Vec3 v1 = v0 + a, v2 = v1 + c;
  rig::KeyedMotion m;
  Quat q = Quat::Identity();
  auto key = [&](double t) {
    m.times.push_back(t);
    m.rotation.push_back({q});
  };
  key(0.0);
  q = q * Quat(Eigen::AngleAxisd(0.5 * v0.norm(), v0.normalized()));
  key(0.5);
  q = q * Quat(Eigen::AngleAxisd(0.05 * v1.norm(), v1.normalized()));
  key(0.55);
  q = q * Quat(Eigen::AngleAxisd(0.45 * v2.norm(), v2.normalized()));
  key(1.0);
  const ClipSmoothness turned = measure_smoothness(m, 0.2, 0.8);
  EXPECT_GT(turned.sharpest_corner, 0.9 * kSpeed) << "both keys are corners";
  EXPECT_LT(turned.back_and_forth, 0.15 * kSpeed) << "-cos 95 degrees of the change: 0.09 of it";
}

TEST(ClipSmoothness, APopIsACornerAsLargeAsItsJumpInSpeed) {
  // Still, then off at 3 rad/s from t = 0.5: the speed jumps by 3 rad/s between two samples.
  const rig::KeyedMotion pop = keyed({0.0, 0.5, 1.0}, [](double t) { return t <= 0.5 ? 0.0 : 3.0 * (t - 0.5); });
  EXPECT_NEAR(measure_smoothness(pop, 0.2, 0.8).sharpest_corner, 3.0, 1e-6);
}

// A solver moving keys one at a time reads the measure near them only, on the same instants as the
// whole: near a pop it sees the pop's corner, away from it none, and over the whole span all of it.
TEST(ClipSmoothness, NearAMovedKeyTheMeasureReadsWhatTheWholeReadsThere) {
  const rig::KeyedMotion pop = keyed({0.0, 0.5, 1.0}, [](double t) { return t <= 0.5 ? 0.0 : 3.0 * (t - 0.5); });
  const SmoothnessGrid grid = smoothness_grid(0.2, 0.8);
  const ClipSmoothness whole = measure_smoothness(pop, 0.2, 0.8);
  EXPECT_NEAR(measure_smoothness_near(pop, grid, 0.45, 0.55).sharpest_corner, whole.sharpest_corner, 1e-9);
  EXPECT_NEAR(measure_smoothness_near(pop, grid, 0.25, 0.35).sharpest_corner, 0.0, 1e-9);
  EXPECT_NEAR(measure_smoothness_near(pop, grid, 0.65, 0.75).sharpest_corner, 0.0, 1e-9);
  const ClipSmoothness all = measure_smoothness_near(pop, grid, 0.2, 0.8);
  EXPECT_EQ(all.sharpest_corner, whole.sharpest_corner);
  EXPECT_EQ(all.jitter, whole.jitter);
  EXPECT_EQ(all.back_and_forth, whole.back_and_forth);
}

// A move just beside a hitch can change how far the velocity strays there: the measure near it
// reads the hitch whole (a window that stopped two samples out read none of it, and the repair's
// moves raised the bench slerps' back-and-forth to 2.4 rad/s unseen).
TEST(ClipSmoothness, NearAHitchTheMeasureReadsItsBackAndForth) {
  const rig::KeyedMotion hitch = keyed({0.0, 0.5, 0.56, 1.06}, [](double t) {
    return 3.0 * (t <= 0.5 ? t : t <= 0.56 ? 0.5 : t - 0.06);
  });
  const SmoothnessGrid grid = smoothness_grid(0.2, 0.9);
  const double whole = measure_smoothness(hitch, 0.2, 0.9).back_and_forth;
  EXPECT_NEAR(whole, 3.0, 1e-6);
  EXPECT_EQ(measure_smoothness_near(hitch, grid, 0.58, 0.6).back_and_forth, whole);
  EXPECT_EQ(measure_smoothness_near(hitch, grid, 0.46, 0.48).back_and_forth, whole);
}

// A solver trying moves of the keys inside a window reads it again only there: the figures are
// those of a fresh measure, move after move, kept or put back.
TEST(ClipSmoothness, RemeasuringAfterAMoveGivesTheFreshFigures) {
  rig::KeyedMotion clip = keyed(frames(1.0), [](double t) { return 0.8 * std::sin(3.0 * t); });
  const SmoothnessGrid grid = smoothness_grid(0.0, 1.0);
  const double t0 = clip.times[10], t1 = clip.times[14];
  NearSmoothness near(grid, t0, t1);
  near.measure(clip);
  for (const double kick : {0.05, -0.2, 0.0, 0.4}) {
    for (size_t k = 11; k <= 13; ++k) clip.rotation[k] = {about_x(0.8 * std::sin(3.0 * clip.times[k]) + kick * (k - 10))};
    const ClipSmoothness again = near.remeasure(clip), fresh = measure_smoothness_near(clip, grid, t0, t1);
    EXPECT_EQ(again.sharpest_corner, fresh.sharpest_corner) << kick;
    EXPECT_EQ(again.jitter, fresh.jitter) << kick;
    EXPECT_EQ(again.back_and_forth, fresh.back_and_forth) << kick;
  }
  EXPECT_GT(measure_smoothness_near(clip, grid, t0, t1).back_and_forth, 1.0) << "the last kick is a hitch";
}

TEST(ClipSmoothness, SamplesTheClipAsGltfPlaysIt) {
  const rig::KeyedMotion slerp = keyed({0.0, 1.0}, [](double t) { return kAngle * t; });
  EXPECT_NEAR(Eigen::AngleAxisd(sample_clip(slerp, 0.25)[0]).angle(), 0.25 * kAngle, 1e-12);
  EXPECT_EQ(sample_clip(slerp, -1.0)[0].coeffs(), slerp.rotation.front()[0].coeffs());
  EXPECT_EQ(sample_clip(slerp, 2.0)[0].coeffs(), slerp.rotation.back()[0].coeffs());
  rig::KeyedMotion step = slerp;
  step.interpolation = rig::KeyInterpolation::kStep;
  EXPECT_EQ(sample_clip(step, 0.9)[0].coeffs(), slerp.rotation.front()[0].coeffs());
}

}  // namespace
}  // namespace untangle::solver

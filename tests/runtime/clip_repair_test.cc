// runtime/clip_repair: the penetrating spans the timeline draws, and repair_clip on a worker that
// the UI polls (progress, cancel, the outcome fetched once, never waiting on the repair).
#include "runtime/clip_repair.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "io/character.h"
#include "rig/forward_kinematics.h"
#include "solver/certify.h"

namespace untangle::runtime {
namespace {

constexpr double kFps = 30.0;
constexpr double kGiveUpSeconds = 300.0;  // a hung worker fails the test; not a timing

struct Slerp {
  io::Character a;
  rig::Body body;
  rig::KeyedMotion keys;  // the benchmark pair's two postures one second apart, slerped
};

rig::KeyedMotion keyed(const rig::Skeleton& skeleton, const std::vector<VecX>& poses) {
  rig::KeyedMotion m;
  for (size_t k = 0; k < poses.size(); ++k) {
    m.times.push_back(double(k));
    m.rotation.emplace_back();
    for (int j = 0; j < skeleton.joint_count(); ++j)
      m.rotation.back().push_back(rig::local_rotation(skeleton.joint(j), poses[k].segment<3>(3 * j)));
  }
  return m;
}

// Benchmark pair 4, whose repair is the quickest (about 2 s; pair 0's 12 s took 107-223 s under
// ASan, near kGiveUpSeconds): these tests are about the worker, the repair is tested on every pair.
Slerp bench_slerp() {
  StatusOr<io::Character> a = io::load_character(UNTANGLE_BENCH_DIR "/pairs/pose_008.glb");
  StatusOr<io::Character> b = io::load_character(UNTANGLE_BENCH_DIR "/pairs/pose_009.glb");
  EXPECT_TRUE(a.is_ok() && b.is_ok());
  Slerp s{*a, rig::build_body(a->skeleton), {}};
  s.keys = keyed(s.a.skeleton, {a->pose, b->pose});
  return s;
}

// Frames of a keyed motion at kFps (per-joint slerp), as the timeline samples a clip.
std::vector<VecX> frames_of(const rig::Skeleton& skeleton, const rig::KeyedMotion& m) {
  std::vector<VecX> frames;
  const int n = 1 + int((m.times.back() - m.times.front()) * kFps);
  for (int f = 0; f < n; ++f) {
    const double t = std::min(m.times.front() + f / kFps, m.times.back());
    size_t i = 0;
    while (i + 2 < m.times.size() && m.times[i + 1] <= t) ++i;
    const double u = (t - m.times[i]) / (m.times[i + 1] - m.times[i]);
    VecX q(skeleton.coordinate_count());
    for (int j = 0; j < skeleton.joint_count(); ++j)
      q.segment<3>(3 * j) = rig::coordinates_from_local_rotation(skeleton.joint(j), m.rotation[i][j].slerp(u, m.rotation[i + 1][j]));
    frames.push_back(q);
  }
  return frames;
}

RepairOutcome wait_for(RepairWorker& worker, std::vector<double>* progress = nullptr) {
  RepairOutcome out;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kGiveUpSeconds);
  while (!worker.fetch(out) && std::chrono::steady_clock::now() < deadline) {
    if (progress) progress->push_back(worker.progress());
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return out;
}

TEST(PenetratingSpans, TheSlerpPenetratesInsideItsDurationAndAClearPoseHeldDoesNot) {
  const Slerp s = bench_slerp();
  const std::vector<PenetratingSpan> spans = penetrating_spans(s.a.skeleton, s.body, frames_of(s.a.skeleton, s.keys), kFps);
  ASSERT_FALSE(spans.empty());
  for (const PenetratingSpan& span : spans) {
    EXPECT_GE(span.t0, 0.0);
    EXPECT_LE(span.t0, span.t1);
    EXPECT_LE(span.t1, 1.0);
    EXPECT_FALSE(span.pairs.empty());
  }
  const VecX rest = rig::rest_pose(s.a.skeleton);  // arms out: clear
  EXPECT_TRUE(penetrating_spans(s.a.skeleton, s.body, {rest, rest, rest}, kFps).empty());
}

TEST(RepairWorker, RepairsOnItsThreadWithRisingProgressAndTheOutcomeIsFetchedOnce) {
  const Slerp s = bench_slerp();
  RepairWorker worker(s.a.skeleton, s.body);
  RepairOutcome none;
  EXPECT_FALSE(worker.fetch(none)) << "nothing started";
  worker.start(s.keys, {});
  EXPECT_TRUE(worker.running());
  std::vector<double> progress;
  const RepairOutcome out = wait_for(worker, &progress);
  ASSERT_TRUE(out.done);
  EXPECT_TRUE(out.error.empty()) << out.error;
  EXPECT_FALSE(worker.running());
  EXPECT_FALSE(worker.fetch(none)) << "fetched once";
  for (size_t i = 1; i < progress.size(); ++i) EXPECT_GE(progress[i], progress[i - 1]);
  EXPECT_TRUE(out.result.clean);
  EXPECT_FALSE(out.result.spans.empty());
  EXPECT_TRUE(solver::check_keyed_motion(s.a.skeleton, s.body, out.result.motion).intersection_free);
}

TEST(RepairWorker, CancelStopsTheRoundsAndStillReturnsAnOutcome) {
  const Slerp s = bench_slerp();
  RepairWorker worker(s.a.skeleton, s.body);
  worker.start(s.keys, {});
  worker.cancel();
  const RepairOutcome out = wait_for(worker);
  ASSERT_TRUE(out.done);
  EXPECT_TRUE(out.error.empty());
  EXPECT_EQ(out.result.motion.times.front(), s.keys.times.front());
  // Destroying a worker mid-repair joins it without waiting for every round.
  RepairWorker dropped(s.a.skeleton, s.body);
  dropped.start(s.keys, {});
}

}  // namespace
}  // namespace untangle::runtime

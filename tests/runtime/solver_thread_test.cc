#include "runtime/solver_thread.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <thread>

#include "io/character.h"
#include "solver/certify.h"
#include "solver/energy.h"
#include "support/test_rig.h"

namespace untangle::runtime {
namespace {

using namespace std::chrono_literals;

class SolverThreadTest : public ::testing::Test {
 protected:
  // Fetches like a 1 kHz frame loop until `done` holds or 10 s pass.
  template <typename Done>
  bool pump(SolverThread& thread, Done done) {
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (std::chrono::steady_clock::now() < deadline) {
      thread.fetch(snapshot_, samples_);
      if (done(snapshot_)) return true;
      std::this_thread::sleep_for(1ms);
    }
    return false;
  }

  rig::Skeleton skeleton_ = testing::make_humanoid();
  rig::Body body_ = rig::build_body(skeleton_);
  Snapshot snapshot_;
  std::vector<Sample> samples_;
  std::mt19937 rng_{21};
};

TEST_F(SolverThreadTest, UnfoldStreamsDescendingEnergyAndFinishesWithThePath) {
  const VecX start = testing::random_clear_pose(skeleton_, body_, rng_);
  SolverThread thread(skeleton_, body_);
  thread.set_steps_per_batch(8);
  thread.start_unfold(start, {});
  ASSERT_TRUE(pump(thread, [](const Snapshot& s) { return s.state == RunState::kFinished; })) << snapshot_.status;
  EXPECT_EQ(snapshot_.mode, Mode::kUnfold);
  ASSERT_GT(samples_.size(), 2u);
  for (size_t i = 1; i < samples_.size(); ++i) EXPECT_LE(samples_[i].energy, samples_[i - 1].energy + 1e-12);
  ASSERT_TRUE(snapshot_.path && !snapshot_.path->empty());
  EXPECT_TRUE((snapshot_.path->front().array() == start.array()).all());
  EXPECT_TRUE((snapshot_.path->back().array() == snapshot_.pose.array()).all());
  EXPECT_NE(snapshot_.status.find("stopped: "), std::string::npos) << snapshot_.status;
  // The motion to play: smoothed, starting and ending where the path does.
  ASSERT_TRUE(snapshot_.motion);
  ASSERT_GE(snapshot_.motion->frames.size(), 2u);
  EXPECT_TRUE((snapshot_.motion->frames.front().array() == start.array()).all());
  EXPECT_TRUE((snapshot_.motion->frames.back().array() == snapshot_.path->back().array()).all());
  EXPECT_TRUE(solver::check_keyed_motion(skeleton_, body_, rig::keyed_from_motion(skeleton_, *snapshot_.motion))
                  .intersection_free);
}

TEST_F(SolverThreadTest, SolverWaitsForFramesAndStepsOnceWhenPaused) {
  const VecX start = testing::random_clear_pose(skeleton_, body_, rng_);
  SolverThread thread(skeleton_, body_);
  thread.set_steps_per_batch(1);
  thread.start_unfold(start, {}, /*paused=*/true);
  ASSERT_TRUE(pump(thread, [](const Snapshot& s) { return s.state == RunState::kPaused; }));
  std::this_thread::sleep_for(20ms);
  thread.fetch(snapshot_, samples_);
  EXPECT_EQ(snapshot_.step, 0);  // paused: no frame credit makes it move
  thread.step_once();
  ASSERT_TRUE(pump(thread, [](const Snapshot& s) { return s.step == 1; }));
  std::this_thread::sleep_for(20ms);
  thread.fetch(snapshot_, samples_);
  EXPECT_EQ(snapshot_.step, 1);
  thread.resume();
  ASSERT_TRUE(pump(thread, [](const Snapshot& s) { return s.step > 3; }));
}

TEST_F(SolverThreadTest, ResetCancelsARunAtOnce) {
  const VecX start = testing::random_clear_pose(skeleton_, body_, rng_);
  SolverThread thread(skeleton_, body_);
  thread.set_steps_per_batch(1);
  thread.start_unfold(start, {});
  ASSERT_TRUE(pump(thread, [](const Snapshot& s) { return s.state == RunState::kRunning; }));
  thread.reset();
  ASSERT_TRUE(pump(thread, [](const Snapshot& s) { return s.state == RunState::kIdle; }));
  EXPECT_EQ(snapshot_.mode, Mode::kIdle);
}

TEST_F(SolverThreadTest, InterpolationJoinsBothPoses) {
  const VecX a = testing::random_clear_pose(skeleton_, body_, rng_);
  const VecX b = testing::random_clear_pose(skeleton_, body_, rng_);
  SolverThread thread(skeleton_, body_);
  thread.set_steps_per_batch(50);
  thread.start_interpolate(a, b, {});
  ASSERT_TRUE(pump(thread, [](const Snapshot& s) { return s.state == RunState::kFinished; })) << snapshot_.status;
  EXPECT_EQ(snapshot_.mode, Mode::kInterpolate);
  ASSERT_TRUE(snapshot_.path);
  ASSERT_GE(snapshot_.path->size(), 2u);
  EXPECT_TRUE((snapshot_.path->front().array() == a.array()).all());
  EXPECT_TRUE((snapshot_.path->back().array() == b.array()).all());
  EXPECT_EQ(snapshot_.other.size(), b.size());
}

// The editor runs the CLI's route: a walk that stalls goes on through both unfolded poses on the
// solver thread, its steps streamed as they happen (no silent re-run of the whole walk at the end).
TEST_F(SolverThreadTest, AStalledInterpolationStreamsItsFallbackAndFinishes) {
  const io::Character rig = *io::load_character(UNTANGLE_BENCH_DIR "/rig.glb");
  const rig::Body body = rig::build_body(rig.skeleton);
  const VecX a = *io::match_pose(rig, *io::load_character(UNTANGLE_BENCH_DIR "/unfold/pose_000.glb"));
  const VecX b = *io::match_pose(rig, *io::load_character(UNTANGLE_BENCH_DIR "/unfold/pose_004.glb"));
  const solver::InterpolateResult direct_only = [&] {
    solver::InterpolateOptions o;
    o.allow_fallback = false;
    return solver::interpolate(rig.skeleton, body, a, b, o);
  }();
  ASSERT_FALSE(direct_only.success);
  SolverThread thread(rig.skeleton, body);
  thread.set_steps_per_batch(200);
  thread.start_interpolate(a, b, {});
  int published_past_the_walk = 0;
  ASSERT_TRUE(pump(thread, [&](const Snapshot& s) {
    if (s.state == RunState::kRunning && s.step > direct_only.iterations) ++published_past_the_walk;
    return s.state == RunState::kFinished || s.state == RunState::kFailed;
  })) << snapshot_.status;
  ASSERT_EQ(snapshot_.state, RunState::kFinished) << snapshot_.status;
  EXPECT_NE(snapshot_.status.find("through unfolded poses"), std::string::npos) << snapshot_.status;
  EXPECT_GT(published_past_the_walk, 1);  // the fallback's progress was shown, not only its end
  ASSERT_TRUE(snapshot_.path);
  EXPECT_TRUE((snapshot_.path->back().array() == b.array()).all());
  EXPECT_TRUE(solver::check_path(rig.skeleton, body, *snapshot_.path).intersection_free);
}

TEST_F(SolverThreadTest, IntersectingStartBecomesAStatusNotACrash) {
  VecX q = rig::rest_pose(skeleton_);
  q[3 * skeleton_.find("LeftArm") + 2] = kPi;  // the arm turned back through the neck
  SolverThread thread(skeleton_, body_);
  thread.start_unfold(q, {});
  ASSERT_TRUE(pump(thread, [](const Snapshot& s) { return s.state == RunState::kFailed; }));
  EXPECT_NE(snapshot_.status.find("intersects"), std::string::npos);
  // It names the pair, in the segment names info and the panels use.
  EXPECT_NE(snapshot_.status.find("->"), std::string::npos) << snapshot_.status;
  EXPECT_NE(snapshot_.status.find(" touch"), std::string::npos) << snapshot_.status;
}

TEST_F(SolverThreadTest, AnUntangleRunStopsAtItsMarginAndHoldsWhatIsNotMovable) {
  const VecX start = testing::random_clear_pose(skeleton_, body_, rng_);
  const double start_clearance = solver::RepulsiveEnergy(skeleton_, body_).evaluate(start).min_clearance;
  UnfoldGoal goal;
  goal.until_clear = start_clearance + 0.002;
  goal.movable.assign(skeleton_.coordinate_count(), true);
  const int held = 3 * skeleton_.find("RightArm");
  for (int a = 0; a < 3; ++a) goal.movable[held + a] = false;
  SolverThread thread(skeleton_, body_);
  thread.set_steps_per_batch(20);
  thread.start_unfold(start, {}, false, goal);
  ASSERT_TRUE(pump(thread, [](const Snapshot& s) { return s.state == RunState::kFinished; })) << snapshot_.status;
  if (snapshot_.status.find("clear by at least") != std::string::npos) {
    EXPECT_GE(snapshot_.min_clearance, goal.until_clear);
  } else {
    // This pose cannot get that clear: the run says why in words instead.
    EXPECT_NE(snapshot_.status.find("stopped: "), std::string::npos) << snapshot_.status;
  }
  for (int a = 0; a < 3; ++a) EXPECT_EQ(snapshot_.pose[held + a], start[held + a]);
}

// The frame loop must never wait on the solver: with big batches running flat out, fetching holds
// the lock only for a copy. (Issue 3 asks for this.) Wall-clock times include preemption on a
// loaded two-core machine, so the median is judged, and single fetches only against a whole run.
TEST_F(SolverThreadTest, FetchingNeverWaitsOnTheSolversWork) {
  const VecX a = testing::random_clear_pose(skeleton_, body_, rng_);
  const VecX b = testing::random_clear_pose(skeleton_, body_, rng_);
  SolverThread thread(skeleton_, body_);
  thread.set_steps_per_batch(400);
  std::vector<double> fetch_ms;
  while (fetch_ms.size() < 200) {
    if (snapshot_.state != RunState::kRunning) thread.start_interpolate(a, b, {});
    const auto t = std::chrono::steady_clock::now();
    thread.fetch(snapshot_, samples_);
    fetch_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count());
    std::this_thread::sleep_for(1ms);
  }
  std::sort(fetch_ms.begin(), fetch_ms.end());
  EXPECT_LT(fetch_ms[fetch_ms.size() / 2], 0.5) << "max " << fetch_ms.back() << " ms";
  EXPECT_LT(thread.lock_times().max_publish_ms, 50.0);
}

}  // namespace
}  // namespace untangle::runtime

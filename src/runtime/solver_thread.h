#pragma once
// The solver thread and the one channel it shares with the UI (../shared/ARCHITECTURE.md).
//
// The solver steps without the lock and locks only to publish; the UI locks only to fetch or to
// post a command, then works from its own copy. Neither waits on the other for more than a copy.
// Pacing: while running, every fetch grants the solver one batch of steps (steps per frame), so a
// person can watch the body unfold; a large batch size runs it to the end at once.
// A failed step, a NaN or an exception on the solver thread becomes a status in the snapshot; the
// thread keeps running and the UI keeps drawing.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/types.h"
#include "rig/body.h"
#include "rig/motion.h"
#include "rig/skeleton.h"
#include "solver/constraints.h"
#include "solver/interpolate.h"
#include "solver/unfold.h"

namespace untangle::runtime {

enum class Mode { kIdle, kUnfold, kInterpolate };
enum class RunState { kIdle, kRunning, kPaused, kFinished, kFailed };
const char* run_state_name(RunState state);

// What the UI draws: the newest solver state.
struct Snapshot {
  std::uint64_t version = 0;      // increases with every publish
  Mode mode = Mode::kIdle;
  RunState state = RunState::kIdle;
  VecX pose;                      // unfold: the current pose; interpolate: front A
  VecX other;                     // interpolate: front B (empty otherwise)
  double energy = 0.0;            // of `pose` (interpolate: the higher of the two fronts)
  double min_clearance = 0.0;
  int step = 0;
  std::string status;             // a sentence: stop reason, route, or what went wrong
  // When finished (null before): the raw solver path (unfold path or joined A -> B), and the motion
  // to play and export (solver/output_motion.h). Shared, so a fetch copies pointers, not poses.
  std::shared_ptr<const std::vector<VecX>> path;
  std::shared_ptr<const rig::Motion> motion;
};

// One point of the live plots.
struct Sample {
  int step = 0;
  double energy = 0.0;
  double min_clearance = 0.0;
};

// How far an unfold goes: to a clearance margin ("Untangle", until_clear > 0, metres) or until the
// energy settles ("Unfold fully", 0); movable (#coordinates, empty: all) holds the rest still
// ("Untangle the selection only").
struct UnfoldGoal {
  double until_clear = 0.0;
  std::vector<bool> movable;
};

struct LockTimes {
  double max_publish_ms = 0.0;  // longest the solver held the lock
  double max_fetch_ms = 0.0;    // longest the UI held it
};

class SolverThread {
 public:
  // Keeps its own copies of the skeleton and body.
  SolverThread(const rig::Skeleton& skeleton, const rig::Body& body);
  ~SolverThread();  // stops and joins
  SolverThread(const SolverThread&) = delete;
  SolverThread& operator=(const SolverThread&) = delete;

  // Commands (never block on the solver's work): each cancels the run in progress.
  void start_unfold(const VecX& pose, const std::vector<solver::Pin>& pins, bool paused = false,
                    const UnfoldGoal& goal = {});
  void start_interpolate(const VecX& a, const VecX& b, const std::vector<solver::Pin>& pins, bool paused = false);
  void reset();  // back to idle; the UI keeps its own pose
  void pause();
  void resume();
  void step_once();  // one batch while paused
  void set_steps_per_batch(int steps);

  // Copies the newest snapshot into `out` if it is newer than out.version, and appends the plot
  // samples published since the last fetch. Returns whether `out` changed. Grants the next batch.
  bool fetch(Snapshot& out, std::vector<Sample>& samples);
  LockTimes lock_times() const;

 private:
  struct Command;
  struct Run;
  void loop();
  void apply(const Command& command, Run& run);
  void post(Command command);
  void publish(const Run& run, std::vector<Sample>& pending);
  std::string touching_pair(const VecX& q) const;  // "A and B touch": q's closest pair

  rig::Skeleton skeleton_;
  rig::Body body_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::unique_ptr<Command>> commands_;
  Snapshot latest_;
  std::vector<Sample> samples_;
  LockTimes lock_times_;
  int credits_ = 0;         // batches the UI has granted (capped: frames do not pile up)
  int steps_per_batch_ = 4;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace untangle::runtime

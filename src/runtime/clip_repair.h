#pragma once
// The editor's way to repair a clip (solver/repair.h) without blocking a frame: where a clip's
// limbs pass through each other (fast enough for the UI thread), and repair_clip on a worker
// thread with progress, cancel and a result the UI fetches without waiting.
// Threading as in ../shared/ARCHITECTURE.md: the worker runs without the lock and locks only to
// publish its progress or its result; an exception on it becomes an error in the outcome.
#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "rig/body.h"
#include "rig/motion.h"
#include "rig/skeleton.h"
#include "solver/repair.h"

namespace untangle::runtime {

// A stretch of a clip in which capsules penetrate: from the first to the last penetrating frame.
struct PenetratingSpan {
  double t0 = 0.0, t1 = 0.0;        // seconds from the clip's start
  std::vector<std::string> pairs;   // "LeftForeArm->LeftHand and Spine->Chest", deepest first
};

// The spans of `frames` (a clip sampled at `fps`, as the timeline holds it) where some pair's
// clearance is at or below zero. Judged at the frames: a frame's penetration is reported, a pass
// between two frames is not (repair itself checks every instant).
std::vector<PenetratingSpan> penetrating_spans(const rig::Skeleton& skeleton, const rig::Body& body,
                                               const std::vector<VecX>& frames, double fps);

using RepairOptions = solver::RepairOptions;
using RepairResult = solver::RepairResult;
using RepairSpan = solver::RepairSpan;
// "A and B": a pair of Body::pairs in segment names.
std::string pair_label(const rig::Body& body, int pair);

struct RepairOutcome {
  bool done = false;       // the worker finished (result or error below)
  std::string error;       // what went wrong on the worker ("" when it finished)
  RepairResult result;
  double seconds = 0.0;    // how long repair_clip ran
};

class RepairWorker {
 public:
  // Keeps its own copies of the skeleton and body.
  RepairWorker(const rig::Skeleton& skeleton, const rig::Body& body);
  ~RepairWorker();  // cancels and joins
  RepairWorker(const RepairWorker&) = delete;
  RepairWorker& operator=(const RepairWorker&) = delete;

  // Starts repairing `clip` (a copy), cancelling and joining a repair in progress first.
  // options.progress is the worker's own: one set here is replaced.
  void start(const rig::KeyedMotion& clip, RepairOptions options);
  void cancel();               // asks the worker to stop before its next round; what it has is kept
  bool running() const;        // started and not yet fetched
  double progress() const;     // 0..1 of the rounds
  // Moves the outcome into `out` once the worker finished (then running() is false). Never waits
  // on the repair: the worker has published and only its return is joined.
  bool fetch(RepairOutcome& out);

 private:
  void join();

  rig::Skeleton skeleton_;
  rig::Body body_;
  mutable std::mutex mutex_;
  RepairOutcome outcome_;      // guarded by mutex_
  double progress_ = 0.0;      // guarded by mutex_
  bool running_ = false;       // guarded by mutex_
  std::atomic<bool> cancel_{false};
  std::thread thread_;
};

}  // namespace untangle::runtime

#include "runtime/solver_thread.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "solver/interpolation_route.h"
#include "solver/output_motion.h"

namespace untangle::runtime {

const char* run_state_name(RunState state) {
  switch (state) {
    case RunState::kIdle: return "idle";
    case RunState::kRunning: return "running";
    case RunState::kPaused: return "paused";
    case RunState::kFinished: return "finished";
    case RunState::kFailed: return "failed";
  }
  return "unknown";
}

struct SolverThread::Command {
  enum Kind { kUnfold, kInterpolate, kReset, kPause, kResume, kStepOnce, kBatchSize } kind;
  VecX a, b;
  std::vector<solver::Pin> pins;
  bool paused = false;
  int steps = 0;
  UnfoldGoal goal = {};
};

// Everything the solver thread alone touches.
struct SolverThread::Run {
  Mode mode = Mode::kIdle;
  RunState state = RunState::kIdle;
  std::unique_ptr<solver::Unfolder> unfolder;
  std::unique_ptr<solver::InterpolationRoute> route;  // the CLI's route, stepped here
  std::vector<VecX> path;
  VecX a, b;
  solver::InterpolateOptions interpolate_options;
  std::string status;
  rig::Motion motion;  // made once, when the run finishes
  // What the snapshots share once finished (made on the first publish after).
  mutable std::shared_ptr<const std::vector<VecX>> published_path;
  mutable std::shared_ptr<const rig::Motion> published_motion;
  std::vector<solver::Pin> pins;  // held by the smoothing of the motion made at the end
  int step = 0;
  bool step_once = false;
  bool changed = true;  // publish even without credit (commands, finishing)
};

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
}  // namespace

SolverThread::SolverThread(const rig::Skeleton& skeleton, const rig::Body& body)
    : skeleton_(skeleton), body_(body), thread_([this] { loop(); }) {}

SolverThread::~SolverThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void SolverThread::post(Command command) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    commands_.push_back(std::make_unique<Command>(std::move(command)));
  }
  wake_.notify_all();
}

void SolverThread::start_unfold(const VecX& pose, const std::vector<solver::Pin>& pins, bool paused,
                                const UnfoldGoal& goal) {
  Command c{Command::kUnfold, pose, {}, pins, paused, 0, goal};
  post(std::move(c));
}
void SolverThread::start_interpolate(const VecX& a, const VecX& b, const std::vector<solver::Pin>& pins, bool paused) {
  Command c{Command::kInterpolate, a, b, pins, paused, 0};
  post(std::move(c));
}
void SolverThread::reset() { post({Command::kReset, {}, {}, {}, false, 0}); }
void SolverThread::pause() { post({Command::kPause, {}, {}, {}, false, 0}); }
void SolverThread::resume() { post({Command::kResume, {}, {}, {}, false, 0}); }
void SolverThread::step_once() { post({Command::kStepOnce, {}, {}, {}, false, 0}); }
void SolverThread::set_steps_per_batch(int steps) { post({Command::kBatchSize, {}, {}, {}, false, std::max(1, steps)}); }

bool SolverThread::fetch(Snapshot& out, std::vector<Sample>& samples) {
  const auto start = Clock::now();
  bool changed = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (latest_.version != out.version) {
      out = latest_;
      changed = true;
    }
    samples.insert(samples.end(), samples_.begin(), samples_.end());
    samples_.clear();
    credits_ = std::min(credits_ + 1, 2);
    lock_times_.max_fetch_ms = std::max(lock_times_.max_fetch_ms, ms_since(start));
  }
  wake_.notify_all();
  return changed;
}

LockTimes SolverThread::lock_times() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lock_times_;
}

std::string SolverThread::touching_pair(const VecX& q) const {
  const solver::EnergySample s = solver::RepulsiveEnergy(skeleton_, body_).evaluate(q);
  if (s.closest_pair < 0) return "no pair";
  const rig::SegmentPair& p = body_.pairs[s.closest_pair];
  return body_.segments[p.a].name + " and " + body_.segments[p.b].name + " touch";
}

// Applies one command to the run (on the solver thread, outside the lock).
void SolverThread::apply(const Command& command, Run& run) {
  using Kind = Command;
  const rig::Skeleton& skeleton = skeleton_;
  const rig::Body& body = body_;
  switch (command.kind) {
    case Kind::kUnfold: {
      solver::UnfoldOptions options;
      options.pins = command.pins;
      options.until_clear = command.goal.until_clear;
      options.projection.movable = command.goal.movable;
      run = {};
      run.mode = Mode::kUnfold;
      run.unfolder = std::make_unique<solver::Unfolder>(skeleton, body, command.a, options);
      run.pins = command.pins;
      run.path = {command.a};
      run.state = command.paused ? RunState::kPaused : RunState::kRunning;
      if (run.unfolder->reason() == solver::StopReason::kTouching) {
        run.state = RunState::kFailed;
        run.status = "the pose already intersects (" + touching_pair(command.a) +
                     "): untangling starts from an intersection-free pose";
      }
      break;
    }
    case Kind::kInterpolate: {
      run = {};
      run.mode = Mode::kInterpolate;
      run.interpolate_options.pins = command.pins;
      run.pins = command.pins;
      run.a = command.a;
      run.b = command.b;
      run.route = std::make_unique<solver::InterpolationRoute>(skeleton, body, command.a, command.b, run.interpolate_options);
      run.state = command.paused ? RunState::kPaused : RunState::kRunning;
      if (run.route->touching_start()) {
        run.state = RunState::kFailed;
        const bool a_touches = solver::RepulsiveEnergy(skeleton_, body_).evaluate(command.a).min_clearance <= 0.0;
        run.status = std::string("pose ") + (a_touches ? "A" : "B") + " already intersects (" +
                     touching_pair(a_touches ? command.a : command.b) + ")";
      }
      break;
    }
    case Kind::kReset: run = {}; break;
    case Kind::kPause:
      if (run.state == RunState::kRunning) run.state = RunState::kPaused;
      break;
    case Kind::kResume:
      if (run.state == RunState::kPaused) run.state = RunState::kRunning;
      break;
    case Kind::kStepOnce:
      if (run.state == RunState::kPaused) run.step_once = true;
      break;
    case Kind::kBatchSize: break;  // handled by the loop
  }
  run.changed = true;
}

void SolverThread::loop() {
  Run run;
  std::vector<Sample> pending;
  int batch = steps_per_batch_;
  for (;;) {
    std::deque<std::unique_ptr<Command>> commands;
    bool may_step = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] {
        return quit_ || !commands_.empty() || run.changed || run.step_once ||
               (run.state == RunState::kRunning && credits_ > 0);
      });
      if (quit_) return;
      commands.swap(commands_);
      if (run.state == RunState::kRunning && credits_ > 0) {
        --credits_;
        may_step = true;
      }
    }
    for (const auto& command : commands) {
      if (command->kind == Command::kBatchSize) batch = command->steps;
      apply(*command, run);
      if (command->kind != Command::kStepOnce && command->kind != Command::kResume) may_step = false;
      pending.clear();
    }
    if (may_step || run.step_once) {
      run.step_once = false;
      try {
        for (int i = 0; i < batch && (run.state == RunState::kRunning || run.state == RunState::kPaused); ++i) {
          if (run.mode == Mode::kUnfold) {
            if (!run.unfolder->step()) {
              run.state = RunState::kFinished;
              run.status = solver::stop_reason_sentence(run.unfolder->reason(), run.unfolder->options());
            } else {
              run.path.push_back(run.unfolder->pose());
            }
            const double e = run.unfolder->energy();
            if (!std::isfinite(e)) throw std::runtime_error("the energy became " + std::to_string(e));
            pending.push_back({run.unfolder->steps(), e, run.unfolder->min_clearance()});
          } else if (run.mode == Mode::kInterpolate) {
            // A stalled walk goes on to its fallback stages inside the route, streamed like the walk.
            if (!run.route->step()) {
              const solver::InterpolateResult r = run.route->result();
              run.state = r.success ? RunState::kFinished : RunState::kFailed;
              run.path = r.path;
              run.status = std::string("interpolate: ") + solver::route_name(r.route) + ": " + r.detail;
            }
            pending.push_back({run.route->iterations(), std::max(run.route->energy(0), run.route->energy(1)),
                               run.route->min_clearance()});
          }
          if (run.state == RunState::kPaused) break;  // step once: one step
        }
        ++run.step;
        if (run.state == RunState::kFinished && run.motion.frames.empty() && run.path.size() > 1) {
          // Smoothing and checking take tens of milliseconds: here, not on the UI's frame.
          solver::OutputMotionOptions output;
          output.pins = run.pins;
          run.motion = solver::make_output_motion(skeleton_, body_, run.path, output).motion;
        }
      } catch (const std::exception& e) {
        run.state = RunState::kFailed;
        run.status = std::string("the solver failed: ") + e.what();
      }
      run.changed = true;
    }
    if (run.changed) {
      publish(run, pending);
      run.changed = false;
    }
  }
}

void SolverThread::publish(const Run& run, std::vector<Sample>& pending) {
  // Build the snapshot outside the lock; inside, only swap it in.
  Snapshot next;
  next.mode = run.mode;
  next.state = run.state;
  next.status = run.status;
  if (run.mode == Mode::kUnfold) {
    next.pose = run.unfolder->pose();
    next.energy = run.unfolder->energy();
    next.min_clearance = run.unfolder->min_clearance();
    next.step = run.unfolder->steps();
  } else if (run.mode == Mode::kInterpolate) {
    next.pose = run.route->front(0);
    next.other = run.route->front(1);
    next.energy = std::max(run.route->energy(0), run.route->energy(1));
    next.min_clearance = run.route->min_clearance();
    next.step = run.route->iterations();
  }
  if (run.state == RunState::kFinished) {
    if (!run.published_path) {
      run.published_path = std::make_shared<const std::vector<VecX>>(run.path);
      run.published_motion = std::make_shared<const rig::Motion>(run.motion);
    }
    next.path = run.published_path;
    next.motion = run.published_motion;
  }
  const auto start = Clock::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    next.version = latest_.version + 1;
    std::swap(latest_, next);
    samples_.insert(samples_.end(), pending.begin(), pending.end());
    lock_times_.max_publish_ms = std::max(lock_times_.max_publish_ms, ms_since(start));
  }
  pending.clear();
}

}  // namespace untangle::runtime

#include "runtime/clip_repair.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <limits>
#include <utility>

#include "solver/energy.h"

namespace untangle::runtime {

std::string pair_label(const rig::Body& body, int pair) {
  if (pair < 0 || pair >= int(body.pairs.size())) return "no pair";
  return body.segments[body.pairs[pair].a].name + " and " + body.segments[body.pairs[pair].b].name;
}

std::vector<PenetratingSpan> penetrating_spans(const rig::Skeleton& skeleton, const rig::Body& body,
                                               const std::vector<VecX>& frames, double fps) {
  const solver::RepulsiveEnergy energy(skeleton, body);
  std::vector<PenetratingSpan> spans;
  std::vector<double> deepest;  // per pair, the lowest clearance in the open span
  bool open = false;
  std::vector<double> c;
  for (size_t f = 0; f < frames.size(); ++f) {
    energy.evaluate(frames[f], &c);
    const bool hit = std::any_of(c.begin(), c.end(), [](double x) { return x <= 0.0; });
    const double t = fps > 0.0 ? double(f) / fps : 0.0;
    if (hit && !open) {
      spans.push_back({t, t, {}});
      deepest.assign(c.size(), std::numeric_limits<double>::infinity());
    }
    open = hit;
    if (!hit) continue;
    spans.back().t1 = t;
    for (size_t p = 0; p < c.size(); ++p) deepest[p] = std::min(deepest[p], c[p]);
    // The names are written as the span grows, so that a span ending at the last frame has them.
    std::vector<int> pairs;
    for (size_t p = 0; p < deepest.size(); ++p)
      if (deepest[p] <= 0.0) pairs.push_back(int(p));
    std::sort(pairs.begin(), pairs.end(), [&](int a, int b) { return deepest[a] < deepest[b]; });
    spans.back().pairs.clear();
    for (int p : pairs) spans.back().pairs.push_back(pair_label(body, p));
  }
  return spans;
}

RepairWorker::RepairWorker(const rig::Skeleton& skeleton, const rig::Body& body) : skeleton_(skeleton), body_(body) {}

RepairWorker::~RepairWorker() {
  cancel();
  join();
}

void RepairWorker::join() {
  if (thread_.joinable()) thread_.join();
}

void RepairWorker::start(const rig::KeyedMotion& clip, RepairOptions options) {
  cancel();
  join();
  cancel_ = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    outcome_ = RepairOutcome{};
    progress_ = 0.0;
    running_ = true;
  }
  options.progress = [this](double fraction) {
    std::lock_guard<std::mutex> lock(mutex_);
    progress_ = fraction;
    return !cancel_.load();
  };
  thread_ = std::thread([this, clip, options = std::move(options)] {
    RepairOutcome out;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      out.result = solver::repair_clip(skeleton_, body_, clip, options);
    } catch (const std::exception& e) {
      out.error = std::string("repair failed: ") + e.what();
    } catch (...) {
      out.error = "repair failed with an unknown error";
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.done = true;
    std::lock_guard<std::mutex> lock(mutex_);
    outcome_ = std::move(out);
    progress_ = 1.0;
  });
}

void RepairWorker::cancel() { cancel_ = true; }

bool RepairWorker::running() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_;
}

double RepairWorker::progress() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return progress_;
}

bool RepairWorker::fetch(RepairOutcome& out) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!running_ || !outcome_.done) return false;
    out = std::move(outcome_);
    outcome_ = RepairOutcome{};
    running_ = false;
  }
  join();  // the worker has published: it is past its last lock and returning
  return true;
}

}  // namespace untangle::runtime

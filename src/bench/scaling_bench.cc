#include "bench/scaling_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <ctime>

#include "bench/bench_characters.h"
#include "rig/body.h"
#include "solver/energy.h"
#include "solver/interpolate.h"
#include "solver/unfold.h"

namespace untangle::bench {

namespace {

// The machine is shared: figures are this thread's CPU time (time spent waiting for a core is not
// the solver's), and the best of several batches is the one least disturbed by cache sharing.
constexpr int kBatches = 7;
constexpr double kBatchSeconds = 0.02;

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
// Spacing of characters placed one behind the other (metres): close enough for their limbs to
// reach each other (the closest pair is 17 mm apart), far enough that the tangled postures do
// not already interpenetrate (at 0.9 m they do).
constexpr double kContactSpacing = 1.0;

// Best microseconds per call of `work` (which reports how many calls one run made).
double best_us_per_call(const std::function<int()>& work) {
  double best = 1e300;
  for (int b = 0; b < kBatches; ++b) {
    int calls = 0;
    const double t = cpu_seconds();
    double seconds = 0.0;
    while (seconds < kBatchSeconds) {
      calls += work();
      seconds = cpu_seconds() - t;
    }
    best = std::min(best, 1e6 * seconds / calls);
  }
  return best;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

struct Rig {
  std::string name;
  rig::Skeleton skeleton;
  rig::Body body;
  std::vector<VecX> unfold_poses, pair_a, pair_b;
};

Rig make_rig(const std::string& name, rig::Skeleton skeleton) {
  Rig r{name, std::move(skeleton), {}, {}, {}, {}};
  r.body = rig::build_body(r.skeleton);
  return r;
}

// The poses a walk visits: energy + gradient is timed along them, so that the broad phase sees
// the motion it would see in use rather than one pose over and over.
// The walk is exact whatever the pair count, so that both columns time the same poses.
std::vector<VecX> walk_poses(const Rig& rig, const VecX& start) {
  solver::UnfoldOptions exact;
  exact.broad_phase.auto_from_pairs = 0;
  return solver::unfold(rig.skeleton, rig.body, start, exact).path;
}

double energy_us(const Rig& rig, const std::vector<VecX>& poses, bool broad) {
  solver::BroadPhase options;
  options.enabled = broad;
  VecX g;
  return best_us_per_call([&] {
    const solver::RepulsiveEnergy energy(rig.skeleton, rig.body, options);
    for (const VecX& q : poses) energy.evaluate_with_gradient(q, g);
    return static_cast<int>(poses.size());
  });
}

// One row: the exact energy and the broad phase along the walk of every character at once, and
// (for several characters) along the walk of the first while the others stand still.
void print_energy_row(const Rig& rig, const std::vector<VecX>& all_move, const std::vector<VecX>& one_moves) {
  const double exact = energy_us(rig, all_move, false), broad = energy_us(rig, all_move, true);
  std::printf("%-30s %6d %6zu %6zu %8.2f %8.2f", rig.name.c_str(), rig.skeleton.joint_count(), rig.body.pairs.size(),
              all_move.size(), exact, broad);
  if (one_moves.empty()) {
    std::printf(" %6s %8s %8s\n", "-", "-", "-");
    return;
  }
  std::printf(" %6zu %8.2f %8.2f\n", one_moves.size(), energy_us(rig, one_moves, false), energy_us(rig, one_moves, true));
}

// The first character walks (its own unfold), the others hold their postures.
std::vector<VecX> first_walks(const Rig& first, const VecX& start, const std::vector<VecX>& others) {
  std::vector<VecX> poses;
  for (const VecX& q : walk_poses(first, start)) {
    std::vector<VecX> per_character{q};
    per_character.insert(per_character.end(), others.begin(), others.end());
    poses.push_back(repeated_pose(per_character));
  }
  return poses;
}

// Milliseconds and steps of each walk, for the exact energy and the broad phase.
struct WalkTimes {
  std::vector<double> ms;
  int steps = 0;
  int failed = 0;
};

WalkTimes time_unfolds(const Rig& rig, bool broad) {
  WalkTimes w;
  solver::UnfoldOptions options;
  options.broad_phase.enabled = broad;
  options.broad_phase.auto_from_pairs = 0;  // the exact rows stay exact
  for (const VecX& q : rig.unfold_poses) {
    const double t = cpu_seconds();
    const solver::UnfoldResult r = solver::unfold(rig.skeleton, rig.body, q, options);
    w.ms.push_back(1000.0 * (cpu_seconds() - t));
    w.steps += static_cast<int>(r.path.size()) - 1;
    w.failed += r.reason == solver::StopReason::kTouching ? 1 : 0;  // a finger already in the body
  }
  return w;
}

WalkTimes time_interpolations(const Rig& rig, bool broad) {
  WalkTimes w;
  solver::InterpolateOptions options;
  options.broad_phase.enabled = broad;
  options.broad_phase.auto_from_pairs = 0;  // the exact rows stay exact
  options.unfold.broad_phase = options.broad_phase;
  for (size_t i = 0; i < rig.pair_a.size(); ++i) {
    const double t = cpu_seconds();
    const solver::InterpolateResult r = solver::interpolate(rig.skeleton, rig.body, rig.pair_a[i], rig.pair_b[i], options);
    w.ms.push_back(1000.0 * (cpu_seconds() - t));
    w.steps += r.iterations;
    w.failed += r.success ? 0 : 1;
  }
  return w;
}

void print_walk_row(const char* what, const WalkTimes& w, bool broad) {
  double total = 0.0;
  for (double ms : w.ms) total += ms;
  std::printf("  %-12s %-6s median %8.2f ms, %6.2f us/step over %d steps, %d not started or failed\n", what, broad ? "broad" : "exact",
              median(w.ms), w.steps ? 1000.0 * total / w.steps : 0.0, w.steps, w.failed);
}

// Per-step cost of the two walks on the benchmark rig, against one energy + gradient.
void print_step_costs(const Rig& rig) {
  const std::vector<VecX> poses = walk_poses(rig, rig.unfold_poses.front());
  const double one = energy_us(rig, poses, false);
  const double unfold_step = best_us_per_call([&] {
    solver::Unfolder u(rig.skeleton, rig.body, rig.unfold_poses.front(), {});
    int steps = 0;
    while (u.step()) ++steps;
    return std::max(steps, 1);
  });
  const double interpolate_step = best_us_per_call([&] {
    solver::InterpolateOptions options;
    solver::Interpolator walk(rig.skeleton, rig.body, rig.pair_a.front(), rig.pair_b.front(), options);
    int steps = 0;
    while (walk.step()) ++steps;
    return std::max(steps, 1);
  });
  std::printf("per step (%s): unfold %.2f us, interpolate %.2f us; one energy + gradient %.2f us "
              "(target: a step <= 2x one evaluation)\n", rig.name.c_str(), unfold_step, interpolate_step, one);
}

}  // namespace

void print_scaling_table(const ScalingInput& input) {
  const rig::Skeleton& base = *input.skeleton;
  Rig bench = make_rig("benchmark rig", base);
  bench.unfold_poses = input.unfold_poses;
  for (const auto& [a, b] : input.pairs) {
    bench.pair_a.push_back(a);
    bench.pair_b.push_back(b);
  }
  Rig fingers = make_rig("with fingers", with_fingers(base));
  for (const VecX& q : bench.unfold_poses) fingers.unfold_poses.push_back(padded_pose(q, fingers.skeleton));
  for (size_t i = 0; i < bench.pair_a.size(); ++i) {
    fingers.pair_a.push_back(padded_pose(bench.pair_a[i], fingers.skeleton));
    fingers.pair_b.push_back(padded_pose(bench.pair_b[i], fingers.skeleton));
  }
  const VecX& q0 = bench.unfold_poses[0];
  const VecX& q1 = bench.unfold_poses[1];
  const VecX& q2 = bench.unfold_poses[2];
  const VecX& f0 = fingers.unfold_poses[0];
  const VecX& f1 = fingers.unfold_poses[1];
  Rig two = make_rig("2 characters in contact", side_by_side({&base, &base}, kContactSpacing));
  Rig three = make_rig("3 characters in contact", side_by_side({&base, &base, &base}, kContactSpacing));
  Rig mixed = make_rig("3 in contact, 2 with fingers",
                       side_by_side({&fingers.skeleton, &fingers.skeleton, &base}, kContactSpacing));

  print_step_costs(bench);
  std::printf("\nscaling: us per energy + gradient along unfold walks, best of %d batches of thread CPU time\n",
              kBatches);
  std::printf("%-30s %6s %6s %24s %24s\n", "", "", "", "all walk: poses, us", "the first walks: poses, us");
  std::printf("%-30s %6s %6s %6s %8s %8s %6s %8s %8s\n", "rig", "joints", "pairs", "", "exact", "broad", "", "exact",
              "broad");
  print_energy_row(bench, walk_poses(bench, q0), {});
  print_energy_row(fingers, walk_poses(fingers, f0), {});
  print_energy_row(two, walk_poses(two, repeated_pose({q0, q1})), first_walks(bench, q0, {q1}));
  print_energy_row(three, walk_poses(three, repeated_pose({q0, q1, q2})), first_walks(bench, q0, {q1, q2}));
  print_energy_row(mixed, walk_poses(mixed, repeated_pose({f0, f1, q2})), first_walks(fingers, f0, {f1, q2}));
  std::printf("\n%s (%d joints, %zu pairs): the %zu benchmark postures and pairs, fingers straight (CPU time)\n",
              fingers.name.c_str(), fingers.skeleton.joint_count(), fingers.body.pairs.size(),
              fingers.unfold_poses.size());
  for (bool broad : {false, true}) {
    print_walk_row("unfold", time_unfolds(fingers, broad), broad);
    print_walk_row("interpolate", time_interpolations(fingers, broad), broad);
  }
}

}  // namespace untangle::bench

#include "bench/rrt_problem.h"

#include <utility>

namespace untangle::bench {

StatusOr<PeerProblem> load_peer_problem(const std::string& a_path, const std::string& b_path) {
  StatusOr<io::Character> a = io::load_character(a_path, {}, {}, io::kCapsulesOnly);
  if (!a.is_ok()) return a.status();
  StatusOr<io::Character> b = io::load_character(b_path, {}, {}, io::kCapsulesOnly);
  if (!b.is_ok()) return b.status();
  StatusOr<VecX> qb = io::match_pose(*a, *b);
  if (!qb.is_ok()) return qb.status();
  PeerProblem problem{std::move(a.value()), std::move(qb.value()), {}};
  problem.body = rig::build_body(problem.a.skeleton);
  return problem;
}

}  // namespace untangle::bench

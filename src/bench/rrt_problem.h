#pragma once
// One benchmark pair as the peer planner gets it, whether untangle-bench plans it in process or
// untangle-bench-rrt plans it as a command: both poses loaded as the solving commands load them
// (capsules only), B's pose on A's skeleton, and A's capsule pairs.
#include <string>

#include "core/status.h"
#include "core/types.h"
#include "io/character.h"
#include "rig/body.h"

namespace untangle::bench {

struct PeerProblem {
  io::Character a;
  VecX qb;  // pose B on a's skeleton
  rig::Body body;
};

// Errors are the loader's and match_pose's, naming the file.
StatusOr<PeerProblem> load_peer_problem(const std::string& a_path, const std::string& b_path);

}  // namespace untangle::bench

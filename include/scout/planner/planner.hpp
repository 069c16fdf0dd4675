#pragma once
/// The planner interface: given what the agent knows, choose where to go next.

#include <memory>
#include <string>
#include <vector>

#include "scout/core/random.hpp"
#include "scout/heuristic/candidate.hpp"
#include "scout/world/belief.hpp"
#include "scout/world/sensor.hpp"

namespace scout {

/// What a planner sees at a decision.
struct PlanningContext {
  const Belief& belief;
  Cell agent;
  Rng& rng;  ///< the episode's RNG: the only source of randomness
  /// Only decision.best() will be read (a rollout's base policy): the planner
  /// may then leave out of the decision's candidates those that provably cannot
  /// be chosen, and their work. The choice, its path and the RNG draws are the
  /// same either way.
  bool best_only = false;
};

/// The outcome of a decision (an expected outcome, not an error: `chosen` is -1
/// when no frontier can be reached).
struct Decision {
  std::vector<Cell> frontier;         ///< all frontier cells found
  std::vector<Cell> sampled;          ///< the frontier points evaluated first
  std::vector<Candidate> candidates;  ///< the reachable evaluated points
  int chosen = -1;                    ///< index into candidates, -1 when none
  bool fallback = false;              ///< the Sobel frontier was empty: plain frontier used
  bool exhaustive = false;            ///< no sampled point was reachable: all were tried
  std::size_t expansions = 0;         ///< search nodes expanded

  /// Empties every field but `candidates`, keeping the vectors' capacity. The
  /// candidates are left for the next evaluation to overwrite in place, which
  /// reuses their path buffers too.
  void clear() noexcept {
    frontier.clear();
    sampled.clear();
    chosen = -1;
    fallback = false;
    exhaustive = false;
    expansions = 0;
  }

  [[nodiscard]] const Candidate* best() const noexcept {
    return chosen < 0 ? nullptr : &candidates[static_cast<std::size_t>(chosen)];
  }
};

class Planner {
 public:
  virtual ~Planner() = default;
  /// Registered name ("paper", "cost-utility", "nearest", "max-gain").
  [[nodiscard]] virtual std::string name() const = 0;
  /// Chooses the next path, overwriting `out` (whose buffers are reused, so an
  /// episode's decisions allocate little). Implementations may keep state
  /// between calls, such as an incrementally maintained frontier.
  virtual void decide(const PlanningContext& context, Decision& out) = 0;
  /// Convenience: the decision as a fresh value.
  Decision decide(const PlanningContext& context) {
    Decision out;
    decide(context, out);
    return out;
  }
};

}  // namespace scout

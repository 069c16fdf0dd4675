#pragma once
/// "bound": the clairvoyant one-step rollout. It knows the true map, so it is
/// not a deployable planner but an upper bound on what a one-step look-ahead
/// over the base policy can gain: each candidate of the base policy's decision
/// is scored by its rollout cost on the truth (rollout.hpp), and the cheapest
/// is chosen (ties to the base policy's own choice).
///
/// A base that offers one candidate (the nearest frontier, explore-lite)
/// would leave nothing to choose from, so its choice is joined by the points
/// Algorithm 1 samples with the config's frontier parameters (N, k). Its own
/// choice stays among the candidates with its own path, so with a
/// deterministic base (one that draws no random numbers: nearest,
/// explore-lite) and full-length rollouts the look-ahead can only improve on
/// it (Bertsekas' cost improvement of rollout): each decision's rollout cost
/// is at most the base's cost from the same state. For that, full-length
/// rollouts that stop short (the base found no frontier: stuck) count as
/// infinitely costly, and when every rollout is stuck the base's own choice
/// is kept.
///
/// Seeds: the planner draws one 64-bit value from the episode's RNG per
/// decision (after the base policy's and the sample's draws); the rollouts are
/// seeded from it.

#include <memory>

#include "scout/planner/planner.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/rollout.hpp"

namespace scout {

class ClairvoyantPlanner final : public Planner {
 public:
  /// `truth` must outlive the planner. config.name is "bound". Rollouts end
  /// by the episode's end rule `done_unexplored` (CoverageTarget).
  ClairvoyantPlanner(const PlannerConfig& config, const SensorModel& sensor,
                     const OccupancyGrid& truth, std::int64_t done_unexplored = 0);
  [[nodiscard]] std::string name() const override { return "bound"; }
  using Planner::decide;
  void decide(const PlanningContext& context, Decision& out) override;

 private:
  void joinSample(const PlanningContext& context, Decision& out);

  const OccupancyGrid& truth_;
  Connectivity connectivity_;
  bool full_rollouts_;  // horizon 0: a rollout that stops short is stuck
  std::size_t done_unexplored_;
  std::unique_ptr<Planner> base_;
  std::unique_ptr<Planner> sampler_;  // Algorithm 1's points beside a one-candidate base
  Decision sampled_;
  RolloutEvaluator rollouts_;
  CoverageTarget target_;
  std::vector<RolloutCost> costs_;
};

/// The base policy of a look-ahead planner config: its `lookahead.base` name
/// with the config's frontier parameters.
PlannerConfig lookaheadBase(const PlannerConfig& config);

/// Number of reachable candidates of a decision.
std::size_t reachableCandidates(const Decision& decision) noexcept;

}  // namespace scout

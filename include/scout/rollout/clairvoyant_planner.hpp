#pragma once
/// "bound": the clairvoyant one-step rollout. It knows the true map, so it is
/// not a deployable planner but an upper bound on what a one-step look-ahead
/// over the base policy can gain: each candidate of the base policy's decision
/// is scored by its rollout cost on the truth (rollout.hpp), and the cheapest
/// is chosen (ties to the base policy's own choice).
///
/// Seeds: the planner draws one 64-bit value from the episode's RNG per
/// decision (after the base policy's sampling); the rollouts are seeded from it.

#include <memory>

#include "scout/planner/planner.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/rollout.hpp"

namespace scout {

class ClairvoyantPlanner final : public Planner {
 public:
  /// `truth` must outlive the planner. config.name is "bound".
  ClairvoyantPlanner(const PlannerConfig& config, const SensorModel& sensor,
                     const OccupancyGrid& truth);
  [[nodiscard]] std::string name() const override { return "bound"; }
  using Planner::decide;
  void decide(const PlanningContext& context, Decision& out) override;

 private:
  const OccupancyGrid& truth_;
  Connectivity connectivity_;
  std::unique_ptr<Planner> base_;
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

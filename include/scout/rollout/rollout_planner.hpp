#pragma once
/// "rollout": the deployable one-step rollout. The agent does not know the
/// truth, so each candidate of the base policy's decision is rolled out on K
/// maps hypothesised from the belief: known cells as seen, unknown cells filled
/// from a prior (a generator's sample at the map's size, or all free), and the
/// costs (rollout.hpp) are averaged over the K maps. The cheapest candidate is
/// chosen (ties to the base policy's choice).
///
/// Seeds: one 64-bit value s from the episode's RNG per decision; hypothesised
/// map k is generated with deriveSeed(s, k) and its rollouts are seeded from
/// deriveSeed(s, kRolloutSalt + k). With a time budget, maps are added until
/// the budget is spent (at least one), so decisions then depend on speed.

#include <memory>

#include "scout/planner/planner.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/rollout.hpp"

namespace scout {

/// A map hypothesised from `belief`: known cells as the belief has them,
/// unknown ones from `prior` ("free", or a generator name: its default
/// parameters at the belief's size, seeded with `seed`).
OccupancyGrid hypothesiseMap(const Belief& belief, const std::string& prior, std::uint64_t seed);

class RolloutPlanner final : public Planner {
 public:
  RolloutPlanner(const PlannerConfig& config, const SensorModel& sensor);
  [[nodiscard]] std::string name() const override { return "rollout"; }
  using Planner::decide;
  void decide(const PlanningContext& context, Decision& out) override;

 private:
  LookaheadParams params_;
  Connectivity connectivity_;
  std::unique_ptr<Planner> base_;
  RolloutEvaluator rollouts_;
  std::vector<RolloutCost> costs_;
  std::vector<RolloutCost> sum_;
};

}  // namespace scout

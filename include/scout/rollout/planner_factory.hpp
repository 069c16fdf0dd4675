#pragma once
/// Every registered planner by name (planner_registry.hpp), the look-ahead
/// planners included: what the CLI, the experiment runner and the dataset
/// builder call.

#include <cstdint>
#include <memory>

#include "scout/heuristic/future_return.hpp"
#include "scout/planner/planner.hpp"
#include "scout/planner/planner_registry.hpp"

namespace scout {

/// What a planner may be handed besides its config; each must outlive it.
struct PlannerResources {
  FutureReturnModel* h3 = nullptr;       ///< H3, or the cost-to-go model of "learned"
  const OccupancyGrid* truth = nullptr;  ///< the true map: "bound" needs it
  /// The episode's end rule (EpisodeParams::done_unexplored), which "bound"
  /// rolls out to [cells]; 0: every cell of C.
  std::int64_t done_unexplored = 0;
};

/// Builds any registered planner. Throws ParameterError for bad parameters, a
/// "bound" without the true map, or a "learned" without a model.
std::unique_ptr<Planner> makeExplorationPlanner(const PlannerConfig& config,
                                                const SensorModel& sensor,
                                                const PlannerResources& resources = {});

}  // namespace scout

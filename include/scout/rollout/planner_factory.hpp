#pragma once
/// The one builder of every registered planner (planner_registry.hpp), the
/// look-ahead planners included: what the CLI, the experiment runner, the
/// dataset builder and Python call. It lives here, at the top of the planner
/// stack, because rollout/ registers its planners' factories in the table.

#include <memory>

#include "scout/planner/planner.hpp"
#include "scout/planner/planner_registry.hpp"

namespace scout {

/// Builds any registered planner. Throws ParameterError for bad parameters, a
/// needs_truth planner without the true map, or a cost-to-go planner without
/// its model. Every resource must outlive the planner.
std::unique_ptr<Planner> makePlanner(const PlannerConfig& config, const SensorModel& sensor,
                                     const PlannerResources& resources = {});

}  // namespace scout

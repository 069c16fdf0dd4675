#include "scout/rollout/planner_factory.hpp"

#include "scout/core/error.hpp"
#include "scout/rollout/clairvoyant_planner.hpp"
#include "scout/rollout/rollout_planner.hpp"

namespace scout {

std::unique_ptr<Planner> makeExplorationPlanner(const PlannerConfig& config,
                                                const SensorModel& sensor,
                                                const PlannerResources& resources) {
  config.validate();
  if (config.name == "bound") {
    if (resources.truth == nullptr) {
      throw ParameterError("planner", "bound", "a run that hands the planner the true map");
    }
    return std::make_unique<ClairvoyantPlanner>(config, sensor, *resources.truth,
                                                resources.done_unexplored);
  }
  if (config.name == "rollout") return std::make_unique<RolloutPlanner>(config, sensor);
  return makePlanner(config, sensor, resources.h3);
}

}  // namespace scout

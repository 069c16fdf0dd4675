#include "scout/rollout/planner_factory.hpp"

#include <mutex>

#include "scout/core/error.hpp"
#include "scout/rollout/clairvoyant_planner.hpp"
#include "scout/rollout/rollout_planner.hpp"

namespace scout {

namespace {

std::unique_ptr<Planner> makeBoundPlanner(const PlannerConfig& config, const SensorModel& sensor,
                                          const PlannerResources& resources) {
  if (resources.truth == nullptr) {
    throw ParameterError("planner", config.name, "a run that hands the planner the true map");
  }
  return std::make_unique<ClairvoyantPlanner>(config, sensor, *resources.truth,
                                              resources.done_unexplored);
}

std::unique_ptr<Planner> makeRolloutPlanner(const PlannerConfig& config, const SensorModel& sensor,
                                            const PlannerResources&) {
  return std::make_unique<RolloutPlanner>(config, sensor);
}

// rollout/ registers its planners in the table (planner_registry.hpp) here,
// once, before the first build: the table lives below this layer.
void registerLookaheadPlanners() {
  registerPlannerFactory("bound", makeBoundPlanner);
  registerPlannerFactory("rollout", makeRolloutPlanner);
}

}  // namespace

std::unique_ptr<Planner> makePlanner(const PlannerConfig& config, const SensorModel& sensor,
                                     const PlannerResources& resources) {
  static std::once_flag registered;
  std::call_once(registered, registerLookaheadPlanners);
  config.validate();
  const PlannerTraits& traits = config.traits();
  if (traits.factory == nullptr) {
    throw ParameterError("planner", config.name, "a planner with a registered factory");
  }
  return traits.factory(config, sensor, resources);
}

}  // namespace scout

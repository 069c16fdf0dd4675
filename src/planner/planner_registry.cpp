#include "scout/planner/planner_registry.hpp"

#include "scout/core/error.hpp"
#include "scout/planner/nearest_frontier.hpp"

namespace scout {

std::vector<std::string> plannerNames() { return {"paper", "cost-utility", "max-gain", "nearest"}; }

namespace {
void requireKnown(const std::string& name) {
  for (const std::string& known : plannerNames()) {
    if (known == name) return;
  }
  throw ParameterError("planner", name, "one of: paper, cost-utility, max-gain, nearest");
}
}  // namespace

void PlannerConfig::validate() const {
  requireKnown(name);
  if (name != "nearest") frontier.validate();
}

PlannerConfig defaultPlannerConfig(const std::string& name) {
  requireKnown(name);
  PlannerConfig config;
  config.name = name;
  HeuristicWeights& w = config.frontier.evaluator.weights;
  if (name == "paper") {
    w = {1, 12, 0, 20};
  } else if (name == "cost-utility") {
    w = {1, 15, 0, 0};
  } else if (name == "max-gain") {
    w = {1, 0, 0, 0};
  }
  return config;
}

std::unique_ptr<Planner> makePlanner(const PlannerConfig& config, const SensorModel& sensor,
                                     FutureReturnModel* h3) {
  config.validate();
  if (config.name == "nearest") {
    return std::make_unique<NearestFrontierPlanner>(config.frontier.evaluator.connectivity);
  }
  return std::make_unique<FrontierPlanner>(config.name, config.frontier, sensor, h3);
}

}  // namespace scout

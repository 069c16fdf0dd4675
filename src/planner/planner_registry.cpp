#include "scout/planner/planner_registry.hpp"

#include <algorithm>

#include "scout/core/error.hpp"
#include "scout/grid/map_generator.hpp"
#include "scout/planner/nearest_frontier.hpp"

namespace scout {

std::vector<std::string> classicPlannerNames() {
  return {"paper", "cost-utility", "max-gain", "nearest"};
}

std::vector<std::string> plannerNames() {
  std::vector<std::string> names = classicPlannerNames();
  for (const char* extra : {"bound", "rollout", "learned"}) names.emplace_back(extra);
  return names;
}

namespace {

void requireOneOf(const std::string& parameter, const std::string& value,
                  const std::vector<std::string>& known) {
  if (std::find(known.begin(), known.end(), value) != known.end()) return;
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  throw ParameterError(parameter, value, "one of: " + list);
}

}  // namespace

void LookaheadParams::validate() const {
  requireOneOf("base", base, classicPlannerNames());
  requireInRange("horizon", horizon, 0, 1 << 30);
  requireInRange("rollout seeds", seeds, 1, 64);
  requireInRange("samples", samples, 1, 64);
  std::vector<std::string> priors = mapGeneratorNames();
  priors.emplace_back("free");
  requireOneOf("prior", prior, priors);
  requireInRange("budget_ms", budget_ms, 0.0, 1e6);
  requireInRange("rollout threads", threads, 1, 256);
}

void PlannerConfig::validate() const {
  requireOneOf("planner", name, plannerNames());
  if (name != "nearest") frontier.validate();
  if (isLookahead()) lookahead.validate();
}

bool PlannerConfig::needsModel() const noexcept {
  return name == "learned" || (name != "nearest" && frontier.evaluator.weights.gamma > 0);
}

PlannerConfig defaultPlannerConfig(const std::string& name) {
  requireOneOf("planner", name, plannerNames());
  PlannerConfig config;
  config.name = name;
  HeuristicWeights& w = config.frontier.evaluator.weights;
  if (name == "paper") {
    w = {1, 12, 0, 20};
  } else if (name == "cost-utility" || name == "bound" || name == "rollout") {
    w = {1, 15, 0, 0};
  } else if (name == "max-gain") {
    w = {1, 0, 0, 0};
  } else if (name == "learned") {
    w = {0, 0, 1, 0};
  }
  return config;
}

std::unique_ptr<Planner> makePlanner(const PlannerConfig& config, const SensorModel& sensor,
                                     FutureReturnModel* h3) {
  config.validate();
  if (config.isLookahead()) {
    throw ParameterError("planner", config.name,
                         "a planner built by makeExplorationPlanner (it simulates rollouts)");
  }
  if (config.name == "nearest") {
    return std::make_unique<NearestFrontierPlanner>(config.frontier.evaluator.connectivity);
  }
  if (config.name == "learned" && h3 == nullptr) {
    throw ParameterError("planner", "learned", "a planner given a cost-to-go model");
  }
  return std::make_unique<FrontierPlanner>(config.name, config.frontier, sensor, h3);
}

}  // namespace scout

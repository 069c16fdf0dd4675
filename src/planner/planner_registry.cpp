#include "scout/planner/planner_registry.hpp"

#include <algorithm>
#include <numbers>

#include "scout/core/error.hpp"
#include "scout/grid/map_generator.hpp"
#include "scout/planner/nearest_frontier.hpp"

namespace scout {

namespace {

// The one table of planners. `model_gamma`: the H3 weight a planner takes when
// it is given a model and no explicit gamma; this is where "the paper's planner
// with a model means gamma = 1" is stated, for configs, the CLI and Python.
struct PlannerEntry {
  const char* name;
  PlannerKind kind;
  HeuristicWeights weights;  // alpha : beta : gamma : delta
  double model_gamma;
  bool frontier_params = true;  // reads FrontierPlannerParams (weights, sampling, H4)
};
constexpr PlannerEntry kPlanners[] = {
    {"paper", PlannerKind::Classic, {1, 12, 0, 20}, 1},
    {"cost-utility", PlannerKind::Classic, {1, 15, 0, 0}, 0},
    {"max-gain", PlannerKind::Classic, {1, 0, 0, 0}, 0},
    {"cost-utility-footprint", PlannerKind::Classic, {1, 15, 0, 0}, 0},    // beta per 7 x 7
    {"nearest", PlannerKind::Classic, HeuristicWeights{}, 0, false},       // weights unused
    {"explore-lite", PlannerKind::Classic, HeuristicWeights{}, 0, false},  // ExploreLiteParams
    {"bound", PlannerKind::Lookahead, {1, 15, 0, 0}, 0},
    {"rollout", PlannerKind::Lookahead, {1, 15, 0, 0}, 0},
    {"learned", PlannerKind::Learned, {0, 0, 1, 0}, 1},
};

const PlannerEntry* findPlanner(const std::string& name) {
  for (const PlannerEntry& e : kPlanners) {
    if (name == e.name) return &e;
  }
  return nullptr;
}

}  // namespace

std::vector<std::string> classicPlannerNames() {
  std::vector<std::string> names;
  for (const PlannerEntry& e : kPlanners) {
    if (e.kind == PlannerKind::Classic) names.emplace_back(e.name);
  }
  return names;
}

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const PlannerEntry& e : kPlanners) names.emplace_back(e.name);
  return names;
}

PlannerKind plannerKind(const std::string& name) {
  const PlannerEntry* e = findPlanner(name);
  if (e == nullptr) throw ParameterError("planner", name, "one of the registered planners");
  return e->kind;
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
  if (usesFrontierParams()) frontier.validate();
  if (name == "explore-lite") explore_lite.validate();
  if (isLookahead()) lookahead.validate();
}

bool PlannerConfig::usesFrontierParams() const noexcept {
  const PlannerEntry* e = findPlanner(name);
  return e == nullptr || e->frontier_params;
}

bool PlannerConfig::isLookahead() const noexcept {
  const PlannerEntry* e = findPlanner(name);
  return e != nullptr && e->kind == PlannerKind::Lookahead;
}

bool PlannerConfig::needsModel() const noexcept {
  const PlannerEntry* e = findPlanner(name);
  if (e != nullptr && e->kind == PlannerKind::Learned) return true;
  return usesFrontierParams() && frontier.evaluator.weights.gamma > 0;
}

PlannerConfig defaultPlannerConfig(const std::string& name, bool with_model) {
  requireOneOf("planner", name, plannerNames());
  const PlannerEntry& e = *findPlanner(name);
  PlannerConfig config;
  config.name = name;
  config.frontier.evaluator.weights = e.weights;
  if (with_model) config.frontier.evaluator.weights.gamma = e.model_gamma;
  return config;
}

double footprintBetaScale(const SensorModel& sensor) {
  if (sensor.shape == SensorShape::Laser) {
    const LaserParams& l = sensor.laser;
    return std::numbers::pi * l.range * l.range * (l.fov / 360.0) / 49.0;
  }
  return static_cast<double>(Footprint(sensor).offsets().size()) / 49.0;
}

std::unique_ptr<Planner> makePlanner(const PlannerConfig& config, const SensorModel& sensor,
                                     FutureReturnModel* h3) {
  config.validate();
  if (config.isLookahead()) {
    throw ParameterError("planner", config.name,
                         "a planner built by makeExplorationPlanner (it simulates rollouts)");
  }
  if (config.name == "nearest") {
    return std::make_unique<NearestFrontierPlanner>(config.frontier.evaluator.connectivity,
                                                    config.frontier.reference);
  }
  if (config.name == "explore-lite") {
    return std::make_unique<ExploreLitePlanner>(config.explore_lite,
                                                config.frontier.evaluator.connectivity);
  }
  if (config.name == "cost-utility-footprint") {
    FrontierPlannerParams scaled = config.frontier;
    scaled.evaluator.weights.beta *= footprintBetaScale(sensor);
    return std::make_unique<FrontierPlanner>(config.name, scaled, sensor, h3);
  }
  if (config.name == "learned" && h3 == nullptr) {
    throw ParameterError("planner", "learned", "a planner given a cost-to-go model");
  }
  return std::make_unique<FrontierPlanner>(config.name, config.frontier, sensor, h3);
}

}  // namespace scout

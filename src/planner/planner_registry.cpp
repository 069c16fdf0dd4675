#include "scout/planner/planner_registry.hpp"

#include <algorithm>
#include <numbers>

#include "scout/core/error.hpp"
#include "scout/grid/map_generator.hpp"
#include "scout/planner/nearest_frontier.hpp"

namespace scout {

namespace {

std::unique_ptr<Planner> makeFrontierPlanner(const PlannerConfig& config, const SensorModel& sensor,
                                             const PlannerResources& resources) {
  if (config.traits().model == PlannerModel::CostToGo && resources.h3 == nullptr) {
    throw ParameterError("planner", config.name, "a planner given a cost-to-go model");
  }
  return std::make_unique<FrontierPlanner>(config.name, config.frontier, sensor, resources.h3);
}

std::unique_ptr<Planner> makeFootprintPlanner(const PlannerConfig& config,
                                              const SensorModel& sensor,
                                              const PlannerResources& resources) {
  FrontierPlannerParams scaled = config.frontier;
  scaled.evaluator.weights.beta *= footprintBetaScale(sensor);
  return std::make_unique<FrontierPlanner>(config.name, scaled, sensor, resources.h3);
}

std::unique_ptr<Planner> makeNearestPlanner(const PlannerConfig& config, const SensorModel&,
                                            const PlannerResources&) {
  return std::make_unique<NearestFrontierPlanner>(config.frontier.evaluator.connectivity,
                                                  config.frontier.reference);
}

std::unique_ptr<Planner> makeExploreLitePlanner(const PlannerConfig& config, const SensorModel&,
                                                const PlannerResources&) {
  return std::make_unique<ExploreLitePlanner>(config.explore_lite,
                                              config.frontier.evaluator.connectivity);
}

// The one table of planners; a field left out takes PlannerTraits' default
// (frontier parameters, an optional H3 model, gamma 0 with it, no shipped
// model, the belief only, several candidates).
PlannerTraits kPlanners[] = {
    {.name = "paper",
     .summary = "the paper's planner: alpha H1 - beta H2 + gamma H3 + delta H4",
     .source = "Tangri, Joshi, Nayak: Auxiliary Heuristics for Frontier Based Planners",
     .weights = {1, 12, 0, 20},
     .model_gamma = 1,
     .shipped_model = "models/h3_d40_T1.pt",
     .factory = makeFrontierPlanner},
    {.name = "cost-utility",
     .summary = "cost-utility: alpha H1 - beta H2 (the paper's baseline)",
     .source = "Simmons et al.; Moorehead et al.",
     .weights = {1, 15, 0, 0},
     .factory = makeFrontierPlanner},
    {.name = "max-gain",
     .summary = "maximum information gain: H1 only",
     .source = "the classic gain-only baseline",
     .weights = {1, 0, 0, 0},
     .factory = makeFrontierPlanner},
    {.name = "cost-utility-footprint",
     .summary = "cost-utility with beta scaled to the sensor's footprint (x A / 49, A its area)",
     .source = "scout: the paper's 1 : 15 per 7 x 7 footprint",
     .weights = {1, 15, 0, 0},
     .factory = makeFootprintPlanner},
    {.name = "nearest",
     .summary = "the nearest frontier by path length",
     .source = "Yamauchi 1997",
     .params = PlannerParamBlock::None,
     .model = PlannerModel::None,
     .single_candidate = true,
     .factory = makeNearestPlanner},
    {.name = "explore-lite",
     .summary = "ROS explore_lite's frontier cost (potential, gain, minimum size)",
     .source = "ROS m-explore explore_lite; planner/explore_lite.hpp",
     .params = PlannerParamBlock::ExploreLite,
     .model = PlannerModel::None,
     .factory = makeExploreLitePlanner},
    {.name = "bound",
     .summary = "one-step rollout over a base policy on the true map (a clairvoyant bound)",
     .source = "Bertsekas' rollout; rollout/clairvoyant_planner.hpp",
     .kind = PlannerKind::Lookahead,
     .weights = {1, 15, 0, 0},
     .needs_truth = true},
    {.name = "rollout",
     .summary = "the same rollout on maps hypothesised from a prior",
     .source = "Bertsekas' rollout; rollout/rollout_planner.hpp",
     .kind = PlannerKind::Lookahead,
     .weights = {1, 15, 0, 0},
     .samples_prior_maps = true},
    {.name = "learned",
     .summary = "the frontier planner ranking candidates by a learned cost-to-go",
     .source = "scout: learn/cost_to_go_model.hpp",
     .kind = PlannerKind::Learned,
     .weights = {0, 0, 1, 0},
     .model_gamma = 1,
     .model = PlannerModel::CostToGo,
     .shipped_model = "models/cost_to_go.json",
     .factory = makeFrontierPlanner},
};

const PlannerTraits* findPlanner(const std::string& name) {
  for (const PlannerTraits& e : kPlanners) {
    if (name == e.name) return &e;
  }
  return nullptr;
}

}  // namespace

std::span<const PlannerTraits> plannerTable() { return kPlanners; }

const PlannerTraits& plannerTraits(const std::string& name) {
  const PlannerTraits* e = findPlanner(name);
  if (e == nullptr) throw ParameterError("planner", name, "one of the registered planners");
  return *e;
}

void registerPlannerFactory(const std::string& name, PlannerFactory factory) {
  for (PlannerTraits& e : kPlanners) {
    if (name == e.name) {
      e.factory = factory;
      return;
    }
  }
  throw ParameterError("planner", name, "one of the registered planners");
}

std::vector<std::string> classicPlannerNames() {
  std::vector<std::string> names;
  for (const PlannerTraits& e : kPlanners) {
    if (e.kind == PlannerKind::Classic) names.emplace_back(e.name);
  }
  return names;
}

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const PlannerTraits& e : kPlanners) names.emplace_back(e.name);
  return names;
}

PlannerKind plannerKind(const std::string& name) { return plannerTraits(name).kind; }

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
  if (traits().params == PlannerParamBlock::ExploreLite) explore_lite.validate();
  if (isLookahead()) lookahead.validate();
}

bool PlannerConfig::usesFrontierParams() const noexcept {
  const PlannerTraits* e = findPlanner(name);
  return e == nullptr || e->params == PlannerParamBlock::Frontier;
}

bool PlannerConfig::usesExploreLiteParams() const noexcept {
  const PlannerTraits* e = findPlanner(name);
  if (e == nullptr) return false;
  if (e->params == PlannerParamBlock::ExploreLite) return true;
  const PlannerTraits* base = findPlanner(lookahead.base);
  return e->kind == PlannerKind::Lookahead && base != nullptr &&
         base->params == PlannerParamBlock::ExploreLite;
}

bool PlannerConfig::takesModel() const noexcept {
  const PlannerTraits* e = findPlanner(name);
  return e != nullptr && e->model != PlannerModel::None;
}

bool PlannerConfig::isLookahead() const noexcept {
  const PlannerTraits* e = findPlanner(name);
  return e != nullptr && e->kind == PlannerKind::Lookahead;
}

bool PlannerConfig::needsModel() const noexcept {
  const PlannerTraits* e = findPlanner(name);
  if (e != nullptr && e->model == PlannerModel::CostToGo) return true;
  return takesModel() && frontier.evaluator.weights.gamma > 0;
}

bool PlannerConfig::singleCandidate() const noexcept {
  const PlannerTraits* e = findPlanner(name);
  if (e == nullptr) return false;
  if (e->kind != PlannerKind::Lookahead) return e->single_candidate;
  const PlannerTraits* base = findPlanner(lookahead.base);
  return base != nullptr && base->single_candidate;
}

PlannerConfig defaultPlannerConfig(const std::string& name, bool with_model) {
  requireOneOf("planner", name, plannerNames());
  const PlannerTraits& e = plannerTraits(name);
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

}  // namespace scout

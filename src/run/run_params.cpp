#include "scout/run/run_params.hpp"

#include <algorithm>
#include <cmath>

#include "scout/core/data_dir.hpp"
#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/core/version.hpp"
#include "scout/experiment/jobs.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/learn/cost_to_go_model.hpp"
#include "scout/learn/model.hpp"
#include "scout/planner/planner_config_json.hpp"
#include "scout/world/sensor_json.hpp"

namespace scout::run {

Connectivity parseConnectivity(int connectivity) {
  if (connectivity == 4) return Connectivity::Four;
  if (connectivity == 8) return Connectivity::Eight;
  throw ParameterError("--connectivity", std::to_string(connectivity), "4 or 8");
}

PlannerConfig plannerConfig(const RunParams& o, const std::string& name, bool have_model) {
  PlannerConfig config = defaultPlannerConfig(name, have_model);
  config.lookahead = o.lookahead;
  config.explore_lite = o.explore_lite;
  HeuristicWeights& w = config.frontier.evaluator.weights;
  if (!std::isnan(o.alpha)) w.alpha = o.alpha;
  if (!std::isnan(o.beta)) w.beta = o.beta;
  if (!std::isnan(o.gamma)) w.gamma = o.gamma;
  if (!std::isnan(o.delta)) w.delta = o.delta;
  config.frontier.sampling = {o.n, o.k, o.with_nearest};
  EvaluatorParams& e = config.frontier.evaluator;
  e.filter_mask = parsePocketFilterMask(o.filter_mask, "--filter-mask");
  e.filters.combine = parsePocketFilterCombine(o.filter_combine, "--filter-combine");
  e.filters.set = parsePocketFilterSet(o.filter_set, "--filter-set");
  e.filters.counts = parsePocketFilterCounts(o.filter_counts, "--filter-counts");
  e.filters.compare = parsePocketFilterCompare(o.filter_compare, "--filter-compare");
  if (!o.filter_reading.empty()) {
    const PocketFilterReading r = parseReading(o.filter_reading, "--filter-reading");
    e.filter_mask = r.mask;
    e.filters.combine = r.combine;
    e.filters.set = r.set;
    e.filters.counts = r.counts;
    e.filters.compare = r.compare;
  }
  config.frontier.evaluator.connectivity = parseConnectivity(o.connectivity);
  config.frontier.reference = o.reference;
  config.validate();
  return config;
}

EpisodeParams episodeParams(const RunParams& o, double map_resolution) {
  EpisodeParams ep;
  ep.sensor.shape = parseSensorShape(o.sensor);
  ep.sensor.radius = o.radius;
  ep.sensor.occlusion = o.occlusion;
  ep.sensor.laser = o.laser;
  if (o.range_m != 0) {
    if (!(map_resolution > 0)) {
      throw ParameterError("--range-m", formatNumber(o.range_m),
                           "a map with a resolution (a ROS .yaml or HouseExpo .json map); "
                           "give --range in cells otherwise");
    }
    ep.sensor.laser.range = o.range_m / map_resolution;
  }
  ep.connectivity = parseConnectivity(o.connectivity);
  ep.mode = parseExecutionMode(o.replan);
  ep.max_steps = o.max_steps;
  ep.done_unexplored = o.done_unexplored;
  ep.seed = o.episode_seed.value_or(o.seed);
  ep.validate();
  return ep;
}

RunModel loadRunModel(const RunParams& o, const std::vector<std::string>& planners) {
  // The planner whose shipped model (core/data_dir.hpp) a run without
  // --model takes: a cost-to-go planner's always; an H3 planner's only without
  // --no-model and an explicit gamma.
  const PlannerTraits* cost_to_go = nullptr;
  const PlannerTraits* shipped_h3 = nullptr;
  for (const std::string& name : planners) {
    const PlannerTraits& t = plannerTraits(name);
    if (t.model == PlannerModel::CostToGo && cost_to_go == nullptr) cost_to_go = &t;
    if (t.model == PlannerModel::H3 && t.shipped_model != nullptr && shipped_h3 == nullptr) {
      shipped_h3 = &t;
    }
  }
  const bool learned = cost_to_go != nullptr;
  RunModel out;
  out.path = o.model;
  if (out.path.empty() && learned) {
    out.path = shippedFile(cost_to_go->shipped_model).value_or("").string();
  }
  if (out.path.empty() && !learned && !o.no_model && std::isnan(o.gamma) && shipped_h3 != nullptr) {
    out.path = shippedFile(shipped_h3->shipped_model).value_or("").string();
  }
  if (out.path.empty()) return out;
  if (learned) {
    out.model = learn::CostToGoModel::load(out.path);
    return out;
  }
  auto h3 = learn::loadModel(out.path, {o.state_size, 1});
  out.d = h3->d();
  out.model = std::move(h3);
  return out;
}

PictureOptions pictureOptions(const std::string& snapshots, bool overlay, int scale, bool gif,
                              int gif_every) {
  PictureOptions pictures;
  pictures.snapshots = parseSnapshotSpecs(snapshots);
  pictures.overlay = overlay;
  pictures.scale = scale;
  pictures.gif = gif;
  pictures.gif_every = gif_every;
  requireInRange("--scale", pictures.scale, 0, 64);
  requireInRange("--gif-every", pictures.gif_every, 0, 1 << 30);
  return pictures;
}

nlohmann::ordered_json plannerJson(const PlannerConfig& c, const std::string& model_path,
                                   int model_d) {
  nlohmann::ordered_json j = plannerConfigJson(c);
  if (c.needsModel() && !model_path.empty()) {  // needsModel implies an H3 slot
    j["h3_model"] = model_path;
    if (model_d != 0) j["h3_model_d"] = model_d;
  }
  return j;
}

nlohmann::ordered_json runParametersJson(nlohmann::ordered_json map_json, const RunParams& o,
                                         const OccupancyGrid& truth, Cell start,
                                         const std::string& start_rule, const EpisodeParams& ep,
                                         const nlohmann::ordered_json& planner) {
  map_json["seed"] = o.seed;
  map_json["width"] = truth.width();
  map_json["height"] = truth.height();
  nlohmann::ordered_json params;
  params["scout_version"] = kVersion;
  params["map"] = map_json;
  params["start"] = {start.x, start.y};
  params["start_rule"] = start_rule;
  params["episode_seed"] = ep.seed;
  params["planner"] = planner;
  params["sensor"] = sensorJson(ep.sensor);
  params["connectivity"] = o.connectivity;
  params["replan"] = toString(ep.mode);
  params["max_steps"] = stepCap(ep.max_steps, truth.width(), truth.height());
  params["done_unexplored"] = ep.done_unexplored;
  return params;
}

std::string startRule(bool given, bool marked) {
  if (given) return "given";
  return marked ? "marked in the map file" : "largest 4-connected component, map seed";
}

Cell runStart(const OccupancyGrid& truth, std::optional<Cell> given, std::uint64_t seed,
              std::optional<Cell> marked) {
  if (given) return *given;
  if (marked) return *marked;
  const std::optional<Cell> drawn = drawStartCell(truth, startCellSeed(seed));
  if (!drawn) throw Error("the map has no free cell to start from");
  return *drawn;
}

}  // namespace scout::run

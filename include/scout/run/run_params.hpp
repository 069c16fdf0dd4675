#pragma once
/// The parameters of one `scout run` episode as data, with the one validation
/// that the command line and the Python package share: the same checks, the
/// same messages (ParameterError names the CLI option).
///
/// Unset weights (NaN) keep the named planner's defaults; "paper" with an H3
/// model gets gamma = 1, the paper's full planner 1 : 12 : 1 : 20.

#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scout/episode/episode.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/run/episode_output.hpp"

namespace scout::run {

inline constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

/// Planner, sensor, motion, execution and model parameters of an episode.
struct RunParams {
  std::uint64_t seed = 1;                     ///< map seed: start cell and default episode seed
  std::optional<std::uint64_t> episode_seed;  ///< frontier sampling seed (default: seed)
  std::string planner = "paper";
  double alpha = kUnset, beta = kUnset, gamma = kUnset, delta = kUnset;
  int n = 15;                              ///< frontier points per decision
  int k = 12;                              ///< of which the nearest k
  bool with_nearest = false;               ///< also the nearest frontier's cell (SamplingParams)
  std::string filter_mask = "current";     ///< H4 reads: "current", "temp" or "temp-without-point"
  std::string filter_combine = "any";      ///< "any", "all", "count" or "fraction"
  std::string filter_set = "all";          ///< "all" or "larger"
  std::string filter_counts = "explored";  ///< "explored" or "free"
  std::string filter_compare = "ge";       ///< "ge" or "gt"
  std::string
      filter_reading;      ///< all five as MASK.COMBINE.SET.COUNTS.COMPARE; "" : the single ones
  bool reference = false;  ///< the reference evaluation (slow, same result)
  int radius = 3;          ///< sensor radius [cells]
  std::string sensor = "square";  ///< "square", "circle" or "laser"
  bool occlusion = false;
  LaserParams laser;     ///< sensor "laser" only (range in cells)
  double range_m = 0;    ///< laser range [m] (needs a map resolution); 0: laser.range [cells]
  int connectivity = 4;  ///< 4 or 8
  std::string replan = "follow";     ///< "follow" or "receding"
  std::int64_t max_steps = 0;        ///< [steps], 0: 20 W H
  std::int64_t done_unexplored = 0;  ///< end rule [cells] (EpisodeParams::done_unexplored)
  std::string model;                 ///< H3 model file ("" : the default rule)
  bool no_model = false;             ///< do not load the shipped model
  int state_size = 0;                ///< H3 state size d [cells], 0: the model card's
  LookaheadParams lookahead;         ///< "bound" and "rollout" only
  ExploreLiteParams explore_lite;    ///< "explore-lite" only (also as a base policy)
};

/// The model of a run: H3 for the paper planner, or the "learned" planner's
/// cost-to-go model; null for none.
struct RunModel {
  std::unique_ptr<FutureReturnModel> model;
  std::string path;
  int d = 0;  ///< H3 state size [cells]; 0 for a cost-to-go model
};

/// Throws ParameterError unless connectivity is 4 or 8.
Connectivity parseConnectivity(int connectivity);

/// The planner `name` with the run's weights, sampling and evaluation options,
/// validated. `have_model`: an H3 model is loaded (paper then defaults to gamma 1).
PlannerConfig plannerConfig(const RunParams& params, const std::string& name, bool have_model);

/// The episode's sensor, motion, execution mode, step cap and seed, validated.
/// `map_resolution` [m / cell] (0: the map has none) turns range_m into cells;
/// range_m without a resolution throws ParameterError.
EpisodeParams episodeParams(const RunParams& params, double map_resolution = 0);

/// The model of a run over `planners`, loaded and checked before any episode:
/// params.model; else for "learned" the shipped cost-to-go model, for "paper"
/// (unless gamma or no_model says otherwise) the shipped H3 model, when they
/// exist. H3 files are checked against params.state_size.
RunModel loadRunModel(const RunParams& params, const std::vector<std::string>& planners);

/// Picture options of `scout run --out`, validated: snapshot list ("0,c25,end"),
/// overlay, scale [pixels per cell] 0 .. 64, gif, gif_every [steps] 0 .. 2^30.
PictureOptions pictureOptions(const std::string& snapshots, bool overlay, int scale, bool gif,
                              int gif_every);

/// The "planner" object of summary.json. `model_path` / `model_d` describe the
/// model in use ("" / 0 for none; d 0 for a model without a state size).
nlohmann::ordered_json plannerJson(const PlannerConfig& config, const std::string& model_path,
                                   int model_d);

/// The parameters of summary.json for one planner's episode: the map
/// description `map_json` (seed, width and height are added), the start and
/// how it was chosen, the episode seed, planner, sensor, motion and step cap.
/// `start_rule` says how the start was chosen (startRule).
nlohmann::ordered_json runParametersJson(nlohmann::ordered_json map_json, const RunParams& params,
                                         const OccupancyGrid& truth, Cell start,
                                         const std::string& start_rule,
                                         const EpisodeParams& episode,
                                         const nlohmann::ordered_json& planner);

/// The start cell of a run: `given` when set, else the start the map file
/// marks (`marked`, io::MapFile::start), else the start-cell rule with the
/// map seed. Throws scout::Error when the map has no free cell.
Cell runStart(const OccupancyGrid& truth, std::optional<Cell> given, std::uint64_t seed,
              std::optional<Cell> marked = std::nullopt);
/// How runStart chose, as summary.json's "start_rule" says it: "given",
/// "marked in the map file" or "largest 4-connected component, map seed".
std::string startRule(bool given, bool marked);

}  // namespace scout::run

#pragma once
/// An experiment as data: map sets, named planner configurations, episodes,
/// seeds, the world every episode runs in, and which baseline each planner is
/// compared with. Read from TOML (toml++); every unknown key, wrong type and
/// out-of-range value is a ParseError "FILE:LINE: KEY: expected ...".
///
/// Seeds (the rules of core/seed_rules.hpp, shared with datasets and `scout run`):
///   generated map j of size W x H:  map_seed = generatedMapSeed(base_seed, W, H, j)
///   map file j of a list / folder:  map_seed = fileMapSeed(base_seed, j)
///   episode e on a map:             episode_seed = episodeSeed(map_seed, e)
///   start cell, per map:            drawStartCell(map, startCellSeed(map_seed))
///   start cell, per episode:        drawStartCell(map, startCellSeed(episode_seed))
/// The per-map start is the one `scout run --seed MAP_SEED` uses. The episode
/// seed does not depend on the planner, so every planner sees the same maps,
/// starts and sampling streams (paired comparisons). Map sets used for training
/// (issue 5) and for evaluation must have different base seeds.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scout/episode/episode.hpp"
#include "scout/experiment/model_files.hpp"
#include "scout/grid/map_generator.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/heuristic/future_return.hpp"
#include "scout/io/map_file.hpp"
#include "scout/planner/planner_registry.hpp"

namespace scout::experiment {

/// Where episodes start.
enum class StartPolicy : std::uint8_t {
  PerMap,      ///< one start per map, drawn from the map seed (SPEC default)
  PerEpisode,  ///< a start per episode, drawn from the episode seed
  /// The start the map file marks (DungeonMaps' robot marker); maps that mark
  /// none start as PerMap.
  Marker,
};
const char* toString(StartPolicy policy) noexcept;

/// The world every episode of the experiment runs in (EpisodeParams without
/// the seed, plus the start policy).
struct WorldParams {
  SensorModel sensor;
  Connectivity connectivity = Connectivity::Four;
  ExecutionMode mode = ExecutionMode::FollowPath;
  /// Step cap; 0 means 20 * width * height [steps].
  std::int64_t max_steps = 0;
  /// The end rule [cells] (EpisodeParams::done_unexplored); 0: all of C.
  std::int64_t done_unexplored = 0;
  StartPolicy start = StartPolicy::PerMap;
  void validate() const;
};

/// A width x height pair [cells].
struct MapSize {
  int width = 50;
  int height = 50;
  friend bool operator==(const MapSize&, const MapSize&) = default;
};

/// A family of maps: generated (a generator, its parameters, sizes and a count
/// per size) or read from files.
struct MapSetSpec {
  std::string name;  ///< unique in the experiment; letters, digits and _ . : + -
  /// Generator parameters (width and height are replaced by each size); empty
  /// for a file set.
  std::optional<MapGeneratorParams> generator;
  std::vector<MapSize> sizes;  ///< generated sets: the sizes, each its own group
  int count = 0;               ///< generated sets: maps per size, 1 .. 100000
  /// File sets: the map files in order (a folder is listed sorted by file name).
  std::vector<std::filesystem::path> files;
  std::uint64_t base_seed = 0;  ///< see the file comment
  int episodes = 0;             ///< episodes per map; 0 = the experiment's
  /// File sets: how files are read (`resolution` [m / cell] of HouseExpo plans).
  /// In the job params only when it is not the default, so jobs of sets without
  /// the key keep their fingerprints.
  io::MapReadOptions read;
  void validate() const;
};

/// The learned H3 model of a planner (scout's or TorchScript, learn/model.hpp).
struct ModelSpec {
  std::filesystem::path path;  ///< the model file; empty = no model (then gamma must be 0)
  /// State size d [cells] the model must have; 0 = whatever its card says.
  /// ModelFiles::check() replaces it by the model's d.
  int d = 0;
  /// FNV-1a 64 of the model file's bytes, 16 hex digits (set by ModelFiles::check()).
  /// It is in the job params, so a retrained model makes new jobs.
  std::string hash;
};

/// A planner configuration under a label that names it in results and reports.
struct PlannerSpec {
  std::string label;  ///< unique in the experiment; letters, digits and _ . : + -
  PlannerConfig config;
  std::string baseline;  ///< label of the planner S is computed against ("" = none)
  ModelSpec model;
  /// The map sets it runs on; empty = all. Lets costly planners (the rollout
  /// bound) run on a smaller set beside the others' full design.
  std::vector<std::string> map_sets;
  [[nodiscard]] bool runsOn(const std::string& map_set) const {
    return map_sets.empty() ||
           std::find(map_sets.begin(), map_sets.end(), map_set) != map_sets.end();
  }
};

/// The offline optimum of every map and start (issue 24, optimum/optimum.hpp):
/// computed once with the world's sensor, motion and end rule, cached in the
/// results database under the map's fingerprint (experiment/optimum_cache.hpp),
/// and reported as steps / UB and steps / LB. Not in the job params: turning it
/// on for a database adds its optima, never new jobs.
struct OptimumSettings {
  bool enabled = false;  ///< TOML `optimum`
  /// Per map and start [s], (0, 3600] (`optimum_time_limit`): half for the UB's
  /// local search, half for the LP of the LB. Within it the bracket is a pure
  /// function of the map, the start and these settings; a row where it bound
  /// says so (OptimumRow::limited).
  double time_limit_s = 60;
  /// UB perturbations per restart, 0 .. 10^6 (`optimum_perturbations`).
  int perturbations = 300;
  /// Throws ParameterError naming the TOML key and its range.
  void validate() const;
  friend bool operator==(const OptimumSettings&, const OptimumSettings&) = default;
};

struct ExperimentConfig {
  std::string name;
  int episodes = 10;  ///< episodes per map, 1 .. 100000 (a map set may override)
  WorldParams world;
  std::vector<MapSetSpec> map_sets;
  std::vector<PlannerSpec> planners;
  OptimumSettings optimum;
  /// The file it was read from and its text (stored in the results database).
  std::string source_name;
  std::string source_text;

  /// Throws ParameterError for bad parameters, unknown or self baselines and
  /// duplicate labels.
  void validate() const;
  [[nodiscard]] int episodesFor(const MapSetSpec& set) const noexcept {
    return set.episodes > 0 ? set.episodes : episodes;
  }
  /// Index of the planner with this label, or -1.
  [[nodiscard]] int plannerIndex(const std::string& label) const noexcept;
};

/// Parses a TOML experiment. `source_name` is used in messages and relative
/// paths are resolved against `base_dir` (map files; a planner's `model`
/// through `models`, experiment/model_files.hpp). Every model is checked
/// (ModelFiles::check; noModelFiles() refuses configs with models). Throws
/// ParseError.
ExperimentConfig parseExperimentConfig(const std::string& text, const std::string& source_name,
                                       const std::filesystem::path& base_dir,
                                       const ModelFiles& models = noModelFiles());
/// Reads and parses a TOML experiment file; relative paths are resolved against
/// the file's folder.
ExperimentConfig loadExperimentConfig(const std::filesystem::path& path,
                                      const ModelFiles& models = noModelFiles());

/// The config as TOML that parseExperimentConfig reads back into the same jobs
/// (map files as absolute paths).
std::string configToToml(const ExperimentConfig& config);

/// Throws ParameterError unless `name` is 1 .. 64 characters of letters,
/// digits and _ . : + - (names appear in job keys, file names and tables).
void requireLabel(const std::string& what, const std::string& name);

}  // namespace scout::experiment

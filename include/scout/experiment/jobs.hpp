#pragma once
/// The job list of an experiment: one job per (map, planner, episode), each
/// fully determined by its parameters and seeds, so a job gives the same
/// result whichever thread, process or machine runs it.

#include <cstdint>
#include <string>
#include <vector>

#include "scout/core/data_split.hpp"
#include "scout/experiment/config.hpp"

namespace scout::experiment {

/// One (map, planner, episode).
struct Job {
  /// "SET/GROUP/MAP/PLANNER/EPISODE", e.g. "params/50x50/3/1:12/7"; unique.
  std::string key;
  std::size_t set_index = 0;
  std::string map_set;
  /// "WxH" for generated maps, "files" for a file set.
  std::string map_group;
  int map_index = 0;  ///< j within its group
  int width = 0;      ///< [cells]; 0 for a file (known once read)
  int height = 0;     ///< [cells]; 0 for a file
  std::size_t planner_index = 0;
  std::string planner;
  int episode = 0;
  std::uint64_t map_seed = 0;
  std::uint64_t episode_seed = 0;
  /// Canonical JSON of everything the result depends on (map, start rule,
  /// world, planner, seeds). Two jobs with the same key and the same params
  /// give the same result.
  std::string params;
};

/// Expands a validated config into its jobs, ordered by map set, group, map,
/// planner, episode (consecutive jobs share a map). Map files are read to hash
/// their content into the params, so editing a map file changes its jobs.
std::vector<Job> expandJobs(const ExperimentConfig& config);

/// The canonical JSON of a planner (its label, planner/planner_config_json.hpp,
/// and its model's file and hash) and of a world, as in Job::params.
std::string plannerParamsJson(const PlannerSpec& planner);
std::string worldParamsJson(const WorldParams& world);

/// Seeds (see config.hpp).

/// 64-bit FNV-1a (core/data_split.hpp), for fingerprints, file hashes and shards.
using scout::fnv1a64;
/// Fingerprint of a job list: FNV-1a over "key\tparams\n" of the jobs sorted by
/// key, as 16 hex digits. Equal job lists have equal fingerprints.
std::string jobListFingerprint(std::vector<std::pair<std::string, std::string>> key_params);

/// Whether job `key` belongs to shard `index` (1-based) of `count`: by a hash
/// of the key, so shards stay disjoint and stable when jobs are added.
bool inShard(const std::string& key, int index, int count);

/// The map of a job: generated from its seed or read from its file.
OccupancyGrid buildMap(const ExperimentConfig& config, const Job& job);
/// A job's map with the start its file marks, if any (io::MapFile::start).
struct JobMap {
  OccupancyGrid truth;
  std::optional<Cell> marked_start;
};
JobMap buildJobMap(const ExperimentConfig& config, const Job& job);
/// The job's start cell on its map; std::nullopt when the map has no free cell.
/// `marked`: the start the map file marks, used by StartPolicy::Marker.
std::optional<Cell> jobStart(const ExperimentConfig& config, const Job& job,
                             const OccupancyGrid& map, std::optional<Cell> marked = std::nullopt);
/// The episode parameters of a job.
EpisodeParams jobEpisodeParams(const ExperimentConfig& config, const Job& job);

}  // namespace scout::experiment

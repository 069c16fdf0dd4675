#pragma once
/// Running single jobs of an experiment, wherever they run: the runner's
/// threads (runner.hpp) and the Python package's Dask workers both run a job
/// through JobRunner, so a job's row does not depend on where it ran. A job's
/// outcome travels between processes as bytes (encodeJobOutcomes), and only
/// the process that owns the results database turns it into a row.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scout/episode/episode.hpp"
#include "scout/experiment/config.hpp"
#include "scout/experiment/jobs.hpp"

namespace scout::experiment {

/// What running one job gives: everything ResultStore::insert needs besides the job.
struct JobOutcome {
  std::string job_key;
  int width = 0;   ///< [cells]
  int height = 0;  ///< [cells]
  std::optional<Cell> start;
  /// The episode (its trajectory is not kept: only the start is stored).
  EpisodeRecord record;
};

/// Runs jobs of one config, keeping the last map it built (consecutive jobs
/// mostly share a map) and its own instance of every planner's model.
class JobRunner {
 public:
  /// `models` loads the planners' models (null: noModelFiles()); the config
  /// must outlive the runner.
  explicit JobRunner(const ExperimentConfig& config, const ModelFiles* models = nullptr);
  ~JobRunner();
  JobRunner(const JobRunner&) = delete;
  JobRunner& operator=(const JobRunner&) = delete;

  /// Runs `job` (one of expandJobs(config)). Throws as buildJobMap for a map
  /// that cannot be built.
  JobOutcome run(const Job& job);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Outcomes as bytes (a versioned binary format, little-endian; the coverage
/// curve as in the store, encodeCurve), and back. decodeJobOutcomes throws
/// scout::Error for bytes that are truncated or not of this format.
std::string encodeJobOutcomes(const std::vector<JobOutcome>& outcomes);
std::vector<JobOutcome> decodeJobOutcomes(std::string_view bytes);

}  // namespace scout::experiment

#pragma once
/// Running an experiment into a results database: N worker threads run jobs,
/// one writer (the calling thread) stores each finished episode in its own
/// transaction and reports progress.
///
/// Resuming: jobs with a row in the database are skipped. The database keeps
/// the job list it was made for; a config "changed" when its job list differs
/// from the stored one:
///   - a job key both know, with other params (another weight, world, map
///     generator parameter, seed, map file content):  always refused, since
///     the stored results would no longer mean what the config says;
///   - jobs the config adds (more episodes, maps, sizes, planners, map sets)
///     or no longer has:  refused unless `extend`, which adds the new jobs to
///     the list (and runs them); jobs only in the database stay there.
/// The database also keeps, per planner, the hash of a probe episode (a fixed
/// 24 x 24 map, the experiment's world): a build whose planner gives another
/// probe episode would not reproduce the stored results, and is refused unless
/// `allow_other_build`.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <string>

#include "scout/experiment/config.hpp"

namespace scout::experiment {

enum class ProgressStyle : std::uint8_t {
  Auto,   ///< a live bar when the stream is a terminal, else plain lines
  Bar,    ///< a live bar with rate and ETA, redrawn in place
  Lines,  ///< a plain line about every 10 % or 30 s
  None,
};

struct RunOptions {
  std::filesystem::path db;
  int jobs = 1;                    ///< worker threads, 1 .. 256
  int shard_index = 1;             ///< I of --shard I/K, 1 .. shard_count
  int shard_count = 1;             ///< K
  bool extend = false;             ///< allow adding jobs to a database made by another job list
  bool dry_run = false;            ///< check the config against the database, run nothing
  bool allow_other_build = false;  ///< resume although the planners' probe episodes changed
  ProgressStyle progress = ProgressStyle::Auto;
  std::ostream* log = nullptr;   ///< progress and summary lines (none when null)
  bool log_is_terminal = false;  ///< for ProgressStyle::Auto
  /// Called on the calling thread at least every 250 ms while the run goes on
  /// (the Python package checks for Ctrl-C here). An exception it throws stops
  /// the workers after their current episode and propagates; the episodes
  /// committed so far stay.
  std::function<void()> poll;
  /// Loads the planners' models, a copy per worker (experiment/model_files.hpp;
  /// learnModelFiles() for H3 and cost-to-go models). Null: noModelFiles().
  const ModelFiles* models = nullptr;
  void validate() const;
};

/// What a run did, with timings.
struct RunSummary {
  std::size_t jobs_total = 0;    ///< jobs of the config
  std::size_t jobs_added = 0;    ///< added to the database's job list (new db or --extend)
  std::size_t already_done = 0;  ///< of the config's jobs, finished before this run
  std::size_t in_shard = 0;      ///< unfinished jobs of this shard: what this run had to do
  std::size_t ran = 0;           ///< episodes run and stored now
  std::size_t failed = 0;        ///< of which failed (step cap, unreachable frontier)
  double wall_s = 0;             ///< [s] from the first job to the last commit
  double episode_s = 0;          ///< [s] summed wall time of the episodes run
  double write_s = 0;            ///< [s] spent inserting and committing results
  /// With `optimum = true` (experiment/optimum_cache.hpp): map starts whose
  /// optimum was computed now, found in the cache, and the time it took [s].
  std::size_t optima_computed = 0;
  std::size_t optima_cached = 0;
  double optimum_s = 0;
  [[nodiscard]] double episodesPerSecond() const noexcept {
    return wall_s > 0 ? static_cast<double>(ran) / wall_s : 0;
  }
};

/// Runs the config's unfinished jobs of the shard; with `optimum = true`, first
/// computes the optima of its maps that the database lacks (computeOptima). Throws scout::Error
/// when the database belongs to another job list (see the file comment), for a job that cannot run
/// (an unreadable map file) and for database errors; results already committed stay.
RunSummary runExperiment(const ExperimentConfig& config, const RunOptions& options);

/// label -> hash of the probe episode of each planner of the config.
std::map<std::string, std::string> plannerBehaviour(const ExperimentConfig& config,
                                                    const ModelFiles& models = noModelFiles());

}  // namespace scout::experiment

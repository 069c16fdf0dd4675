#pragma once
/// The database side of one experiment run, apart from where its jobs run:
/// opens (or creates) the results database, checks the config against it
/// (runner.hpp: job list, planner behaviour), computes the optima the
/// database lacks, and lists the jobs still to do; then stores finished jobs,
/// one transaction each. runExperiment drives a session with its threads; the
/// Python package drives one with Dask workers that send JobOutcomes back
/// (job_runner.hpp), so both write the same rows through the same code.

#include <memory>
#include <string>
#include <vector>

#include "scout/experiment/config.hpp"
#include "scout/experiment/job_runner.hpp"
#include "scout/experiment/jobs.hpp"
#include "scout/experiment/runner.hpp"

namespace scout::experiment {

class RunSession {
 public:
  /// Validates the options and prepares the database (nothing is written on a
  /// dry run). Throws as runExperiment. `config` must outlive the session.
  RunSession(const ExperimentConfig& config, const RunOptions& options);
  ~RunSession();
  RunSession(const RunSession&) = delete;
  RunSession& operator=(const RunSession&) = delete;

  [[nodiscard]] const ExperimentConfig& config() const noexcept;
  [[nodiscard]] const RunOptions& options() const noexcept;
  /// Every job of the config, in expandJobs order.
  [[nodiscard]] const std::vector<Job>& jobs() const noexcept;
  /// The unfinished jobs of the shard, in job order (empty on a dry run).
  [[nodiscard]] const std::vector<const Job*>& todo() const noexcept;
  /// jobListFingerprint of the config's jobs: a worker that expands the config
  /// to another fingerprint (another map file, another build's job keys) must
  /// not run them.
  [[nodiscard]] const std::string& fingerprint() const noexcept;

  /// Stores the outcome of a job of the config in its own transaction and
  /// counts it in the summary. Returns false, writing nothing, when the job
  /// already has a row (a job that ran twice keeps its first row). Throws
  /// scout::Error for a key that is not a job of the config.
  bool store(const JobOutcome& outcome);
  /// Counts so far; wall_s is set by whoever drives the run.
  [[nodiscard]] RunSummary& summary() noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scout::experiment

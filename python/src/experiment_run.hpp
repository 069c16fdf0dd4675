#pragma once
// What scout.experiment.run shares between its local and its Dask path: the
// run's options from its keywords, and its summary as the dict it returns.

#include <pybind11/pybind11.h>

#include <filesystem>

#include "scout/experiment/learn_model_files.hpp"
#include "scout/experiment/runner.hpp"

namespace scout::python {

inline experiment::RunOptions runOptions(const std::filesystem::path& db, int jobs, bool extend,
                                         bool allow_other_build, bool dry_run) {
  experiment::RunOptions options;
  options.models = &experiment::learnModelFiles();
  options.db = db;
  options.jobs = jobs;
  options.extend = extend;
  options.allow_other_build = allow_other_build;
  options.dry_run = dry_run;
  return options;
}

inline pybind11::dict runSummaryDict(const experiment::RunSummary& s) {
  pybind11::dict d;
  d["jobs_total"] = s.jobs_total;
  d["jobs_added"] = s.jobs_added;
  d["already_done"] = s.already_done;
  d["in_shard"] = s.in_shard;
  d["ran"] = s.ran;
  d["failed"] = s.failed;
  d["wall_s"] = s.wall_s;
  d["episode_s"] = s.episode_s;
  d["write_s"] = s.write_s;
  d["episodes_per_s"] = s.episodesPerSecond();
  return d;
}

}  // namespace scout::python

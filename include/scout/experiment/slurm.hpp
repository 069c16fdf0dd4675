#pragma once
/// Slurm job arrays for an experiment: one shard of the job list per array
/// task (`scout experiment run --shard I/K`, each into its own database), and
/// a merge step that runs after every task succeeded (`scout experiment
/// merge`). Three files in a folder:
///   array.sbatch  the array (sbatch --array=1-K), task I runs shard I/K
///   merge.sbatch  merges the K shard databases into the results database
///   submit.sh     submits the array, then the merge with --dependency=afterok
/// The scripts are plain bash with #SBATCH comments, so they also run without
/// Slurm: SLURM_ARRAY_TASK_ID=I bash array.sbatch for I = 1 .. K, then bash
/// merge.sbatch (how the tests check them). A task that is rerun (requeued)
/// resumes its shard database, and the merge may be rerun.

#include <filesystem>
#include <string>
#include <vector>

namespace scout::experiment {

struct SlurmArrayParams {
  std::filesystem::path config;  ///< the experiment config (made absolute in the scripts)
  std::filesystem::path db;      ///< the merged results database
  int array = 1;                 ///< K: array tasks = shards, 1 .. 100000
  int cpus = 1;                  ///< per task: --cpus-per-task and --jobs, 1 .. 256
  std::string time;              ///< --time of each task, e.g. "2:00:00" ("" = the cluster's)
  std::string partition;         ///< --partition ("" = the cluster's default)
  std::string job_name;          ///< --job-name ("" = "scout-" + the config's name)
  /// The scout executable the tasks run (made absolute when it names a file).
  std::filesystem::path scout = "scout";
  /// Where the shard databases and logs go ("" = next to db, DB-STEM-shards/).
  std::filesystem::path work_dir;
  /// Throws ParameterError naming the option (--array, --cpus, ...) and its range.
  void validate() const;
};

/// The three files' text.
struct SlurmScripts {
  std::string array;
  std::string merge;
  std::string submit;
};

/// The scripts for the parameters; `config_name` names the jobs by default.
SlurmScripts slurmArrayScripts(const SlurmArrayParams& params, const std::string& config_name);

/// Writes array.sbatch, merge.sbatch and submit.sh (executable) into `dir`
/// (created if missing); returns their paths in that order.
std::vector<std::filesystem::path> writeSlurmScripts(const SlurmScripts& scripts,
                                                     const std::filesystem::path& dir);

/// `text` quoted for bash (single quotes).
std::string shellQuote(const std::string& text);

}  // namespace scout::experiment

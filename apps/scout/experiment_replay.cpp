// `scout experiment replay DB --job KEY --out DIR`: runs one stored job again
// from the config the database keeps (its jobs are deterministic), checks that
// it gives the stored outcome, and writes what `scout run --out` writes,
// replay.html included.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/jobs.hpp"
#include "scout/experiment/learn_model_files.hpp"
#include "scout/experiment/store.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "scout/run/episode_output.hpp"
#include "scout/run/run_params.hpp"

namespace scout::cli {
namespace {

using namespace scout::experiment;

struct ReplayCli {
  std::string db;
  std::string job;
  std::string out;
  std::string config_dir;
  bool no_gif = false;
  bool quiet = false;
};

void replayJob(const ReplayCli& o) {
  const ResultStore store(o.db, ResultStore::Mode::ReadOnly);
  store.requireInitialized();
  const StoreMeta meta = store.storeMeta();
  const auto stored_jobs = store.jobs();
  const auto stored = stored_jobs.find(o.job);
  if (stored == stored_jobs.end()) {
    throw Error(o.db + ": no job '" + o.job + "' (keys look like SET/GROUP/MAP/PLANNER/EPISODE; " +
                "`scout experiment report` lists them in episodes.csv)");
  }
  // Relative map and model paths of the stored config resolve against the
  // folder the config was in; by default the database's own folder.
  const std::filesystem::path base = o.config_dir.empty()
                                         ? std::filesystem::absolute(o.db).parent_path()
                                         : std::filesystem::path(o.config_dir);
  const ExperimentConfig config =
      parseExperimentConfig(meta.config_text, o.db + " (stored config)", base, learnModelFiles());
  const std::vector<Job> jobs = expandJobs(config);
  const auto job =
      std::find_if(jobs.begin(), jobs.end(), [&](const Job& j) { return j.key == o.job; });
  if (job == jobs.end() || job->params != stored->second) {
    throw Error(o.db + ": the stored config no longer gives job '" + o.job +
                "' as stored (a map file moved or changed?); try --config-dir with the " +
                "config's folder");
  }

  const JobMap map = buildJobMap(config, *job);
  const std::optional<Cell> start = jobStart(config, *job, map.truth, map.marked_start);
  if (!start) throw Error("job '" + o.job + "': its map has no free cell to start from");
  const PlannerSpec& spec = config.planners[static_cast<std::size_t>(job->planner_index)];
  const std::unique_ptr<FutureReturnModel> model = learnModelFiles().load(spec);
  const EpisodeParams params = jobEpisodeParams(config, *job);
  const auto planner =
      makePlanner(spec.config, config.world.sensor,
                  PlannerResources{model.get(), &map.truth, config.world.done_unexplored});
  run::TraceObserver trace;
  const EpisodeRecord record = runEpisode(map.truth, *start, *planner, params, &trace);

  for (const ResultRow& row : store.results()) {
    if (row.job_key != o.job) continue;
    if (row.steps != record.steps || row.covered != record.covered) {
      throw Error("job '" + o.job + "' ran again in " + std::to_string(record.steps) +
                  " steps, stored: " + std::to_string(row.steps) +
                  " (this build's planner behaves differently from the one that ran it)");
    }
  }

  nlohmann::ordered_json parameters;
  parameters["experiment"] = {
      {"database", o.db}, {"config", meta.config_name}, {"job", o.job}, {"planner", spec.label}};
  parameters["job_params"] = nlohmann::ordered_json::parse(job->params);
  run::PictureOptions pictures = run::pictureOptions("0,c25,c50,c75,end", true, 0, !o.no_gif, 0);
  const run::EpisodeOutput out{map.truth,           record,
                               trace.decisions,     trace.explored,
                               config.world.sensor, &trace.explored_log,
                               params.connectivity, spec.config.name};
  const auto written = run::writeEpisodeFiles(o.out, out, pictures, parameters);
  if (!o.quiet) {
    std::cout << o.job << ": " << (record.success() ? "coverage complete" : record.failure)
              << " in " << record.steps << " steps (as stored); wrote " << written.size()
              << " files to " << o.out << " (open " << o.out << "/replay.html)\n";
  }
}

}  // namespace

void addExperimentReplayCommand(CLI::App& experiment, int& exit_code) {
  auto o = std::make_shared<ReplayCli>();
  CLI::App* cmd = experiment.add_subcommand(
      "replay", "Run one stored job again and write its files and replay.html");
  cmd->add_option("db", o->db, "Results database")->required()->check(CLI::ExistingFile);
  cmd->add_option("--job", o->job, "The job's key (SET/GROUP/MAP/PLANNER/EPISODE)")->required();
  cmd->add_option("--out", o->out, "Folder for the files")->required();
  cmd->add_option("--config-dir", o->config_dir,
                  "Folder the config's relative paths refer to (default: the database's)");
  cmd->add_flag("--no-gif", o->no_gif, "Do not write the animated GIF");
  cmd->add_flag("-q,--quiet", o->quiet, "No summary line");
  cmd->callback([o, &exit_code] {
    replayJob(*o);
    exit_code = 0;
  });
}

}  // namespace scout::cli

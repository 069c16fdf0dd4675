// `scout experiment slurm CONFIG --array K --db DB`: the sbatch files of a
// Slurm job array, one shard per task, and the merge after it
// (experiment/slurm.hpp).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "scout/experiment/config.hpp"
#include "scout/experiment/learn_model_files.hpp"
#include "scout/experiment/slurm.hpp"

namespace scout::cli {
namespace {

using namespace scout::experiment;

struct SlurmCli {
  SlurmArrayParams params;
  std::string out;
  bool quiet = false;
};

void slurmCommand(const SlurmCli& o, const std::string& self) {
  // The config is read now, so a broken one fails here and not on the cluster.
  const ExperimentConfig config = loadExperimentConfig(o.params.config, learnModelFiles());
  SlurmArrayParams params = o.params;
  if (params.scout.empty()) params.scout = self;
  const SlurmScripts scripts = slurmArrayScripts(params, config.name);
  std::filesystem::path dir = o.out;
  if (dir.empty()) {
    const std::filesystem::path db = std::filesystem::absolute(params.db);
    dir = db.parent_path() / (db.stem().string() + "-slurm");
  }
  const std::vector<std::filesystem::path> files = writeSlurmScripts(scripts, dir);
  if (o.quiet) return;
  std::cout << "wrote " << files[0].string() << " (" << params.array << " array tasks, "
            << params.cpus << " cpu(s) each), " << files[1].string() << " and " << files[2].string()
            << "; submit with: bash " << files[2].string() << '\n';
}

}  // namespace

void addExperimentSlurmCommand(CLI::App& experiment, int& exit_code) {
  auto o = std::make_shared<SlurmCli>();
  o->params.scout.clear();  // default: this executable
  CLI::App* s = experiment.add_subcommand(
      "slurm", "Write the sbatch files of a Slurm job array: one shard per task, then the merge");
  s->add_option("config", o->params.config, "Experiment config (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  s->add_option("--db", o->params.db, "The merged results database")->required();
  s->add_option("--array", o->params.array, "K: array tasks, one shard I/K each")->required();
  s->add_option("--cpus", o->params.cpus, "CPUs (worker threads) per task")->capture_default_str();
  s->add_option("--time", o->params.time, "Time limit per task (sbatch --time)");
  s->add_option("--partition", o->params.partition, "Slurm partition");
  s->add_option("--job-name", o->params.job_name, "Job name (default: scout-CONFIG_NAME)");
  s->add_option("--scout", o->params.scout,
                "The scout executable the tasks run (default: this one)");
  s->add_option("--work-dir", o->params.work_dir,
                "Shard databases and logs (default: DB_STEM-shards/ next to the database)");
  s->add_option("--out", o->out, "Folder for the files (default: DB_STEM-slurm/ next to it)");
  s->add_flag("-q,--quiet", o->quiet, "No summary");
  s->callback([o, &exit_code] {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    slurmCommand(*o, ec ? std::string("scout") : self.string());
    exit_code = 0;
  });
}

}  // namespace scout::cli

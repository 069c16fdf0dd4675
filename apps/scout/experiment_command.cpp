// `scout experiment run | merge | report`: sweeps from a config file into a
// resumable SQLite database, merging shard databases, and the report.
#include <unistd.h>

#include <iostream>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/learn_model_files.hpp"
#include "scout/experiment/merge.hpp"
#include "scout/experiment/report.hpp"
#include "scout/experiment/runner.hpp"

namespace scout::cli {
namespace {

using namespace scout::experiment;

int defaultJobs() { return static_cast<int>(std::max(1U, std::thread::hardware_concurrency())); }

ProgressStyle parseProgress(const std::string& text) {
  if (text == "auto") return ProgressStyle::Auto;
  if (text == "bar") return ProgressStyle::Bar;
  if (text == "lines") return ProgressStyle::Lines;
  if (text == "none") return ProgressStyle::None;
  throw ParameterError("--progress", text, "one of: auto, bar, lines, none");
}

struct RunCli {
  std::string config;
  std::string db;
  int jobs = defaultJobs();
  std::string shard = "1/1";
  bool extend = false;
  bool dry_run = false;
  bool allow_other_build = false;
  std::string progress = "auto";
  bool quiet = false;
};

void runCommand(const RunCli& o) {
  const ExperimentConfig config = loadExperimentConfig(o.config, learnModelFiles());
  RunOptions options;
  options.models = &learnModelFiles();
  options.db = o.db;
  options.jobs = o.jobs;
  std::tie(options.shard_index, options.shard_count) = parseShard(o.shard);
  options.extend = o.extend;
  options.dry_run = o.dry_run;
  options.allow_other_build = o.allow_other_build;
  options.progress = o.quiet ? ProgressStyle::None : parseProgress(o.progress);
  options.log = o.quiet ? nullptr : &std::cerr;
  options.log_is_terminal = isatty(STDERR_FILENO) != 0;
  const RunSummary summary = runExperiment(config, options);
  if (o.dry_run && !o.quiet) {
    std::cout << "dry run: " << summary.jobs_total << " jobs, " << summary.jobs_added
              << " new to the database, " << summary.already_done << " finished, "
              << summary.in_shard << " would run\n";
  }
}

struct ReportCli {
  std::string db;
  std::string out;
  std::string baseline;
  std::string metric = "steps";
  double level = 0.95;
  bool no_plots = false;
  bool quiet = false;
};

// results.sqlite -> results-report
std::filesystem::path defaultReportDir(const std::filesystem::path& db) {
  std::filesystem::path dir = db;
  dir.replace_extension();
  return dir.string() + "-report";
}

void reportCommand(const ReportCli& o) {
  const ResultStore store(o.db, ResultStore::Mode::ReadOnly);
  ReportOptions options;
  options.level = o.level;
  options.baseline = o.baseline;
  options.metric = parseReportMetric(o.metric, "--metric");
  const Report report = buildReport(store, options);
  PlotOptions plots;
  plots.enabled = !o.no_plots;
  const std::filesystem::path dir =
      o.out.empty() ? defaultReportDir(o.db) : std::filesystem::path(o.out);
  const WrittenReport written = writeReport(report, dir, plots);
  if (!o.quiet) std::cout << reportMarkdown(report);
  if (!written.plotted && plots.enabled)
    std::cerr << "scout experiment report: " << written.plot_message << '\n';
  if (!o.quiet) {
    std::cerr << "scout experiment report: wrote " << written.files.size() << " files to "
              << dir.string() << '\n';
  }
}

void mergeCommand(const std::string& out, const std::vector<std::string>& inputs, bool quiet) {
  std::vector<std::filesystem::path> paths(inputs.begin(), inputs.end());
  const MergeSummary s = mergeDatabases(out, paths);
  if (!quiet) {
    std::cout << "merged " << s.inputs << " databases into " << out << ": " << s.added
              << " rows added, " << s.identical << " already present (identical); " << s.results
              << " of " << s.jobs << " jobs finished\n";
  }
}

}  // namespace

void addExperimentCommand(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "experiment", "Sweeps over maps, planners and episodes into a results database");
  cmd->require_subcommand(1);

  auto run = std::make_shared<RunCli>();
  CLI::App* r = cmd->add_subcommand(
      "run", "Run (or resume) every job of an experiment config; finished jobs are skipped");
  r->add_option("config", run->config, "Experiment config (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  r->add_option("--db", run->db, "Results database (SQLite; created if missing)")->required();
  r->add_option("-j,--jobs", run->jobs, "Worker threads")->capture_default_str();
  r->add_option("--shard", run->shard, "Run only slice I of K (I/K), for cluster job arrays")
      ->capture_default_str();
  r->add_flag("--extend", run->extend,
              "Allow a config with jobs the database lacks: add them (nothing is removed)");
  r->add_flag("--dry-run", run->dry_run, "Check the config against the database, run nothing");
  r->add_flag("--allow-other-build", run->allow_other_build,
              "Resume although this build's planners behave differently (results will mix)");
  r->add_option("--progress", run->progress, "auto (bar on a terminal), bar, lines or none")
      ->capture_default_str();
  r->add_flag("-q,--quiet", run->quiet, "No progress and no summary");
  r->callback([run, &exit_code] {
    runCommand(*run);
    exit_code = 0;
  });

  auto merge_out = std::make_shared<std::string>();
  auto merge_in = std::make_shared<std::vector<std::string>>();
  auto merge_quiet = std::make_shared<bool>(false);
  CLI::App* m = cmd->add_subcommand(
      "merge", "Merge shard databases of one config; conflicting duplicates are refused");
  m->add_option("out", *merge_out, "Output database (new, or one of the same config)")->required();
  m->add_option("inputs", *merge_in, "Databases to merge")->required()->check(CLI::ExistingFile);
  m->add_flag("-q,--quiet", *merge_quiet, "No summary");
  m->callback([merge_out, merge_in, merge_quiet, &exit_code] {
    mergeCommand(*merge_out, *merge_in, *merge_quiet);
    exit_code = 0;
  });

  auto report = std::make_shared<ReportCli>();
  CLI::App* p =
      cmd->add_subcommand("report", "Tables (Markdown, CSV, JSON) and plots of a results database");
  p->add_option("--db", report->db, "Results database")->required()->check(CLI::ExistingFile);
  p->add_option("--out", report->out, "Folder for the files (default: DB name + -report)");
  p->add_option("--baseline", report->baseline,
                "Compare every planner with this one (default: the config's baselines)");
  p->add_option("--metric", report->metric,
                "What mu and S are of: steps, or travel (1 per straight step, sqrt(2) per "
                "diagonal one)")
      ->capture_default_str();
  p->add_option("--level", report->level, "Confidence level of the intervals")
      ->capture_default_str();
  p->add_flag("--no-plots", report->no_plots, "Tables only");
  p->add_flag("-q,--quiet", report->quiet, "Do not print the table");
  p->callback([report, &exit_code] {
    reportCommand(*report);
    exit_code = 0;
  });

  addExperimentSlurmCommand(*cmd, exit_code);
  addExperimentReplayCommand(*cmd, exit_code);
}

std::pair<int, int> parseShard(const std::string& text) {
  int index = 0;
  int count = 0;
  char slash = 0;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &index, &slash, &count, &rest) != 3 || slash != '/' ||
      count < 1 || index < 1 || index > count) {
    throw ParameterError("--shard", text, "I/K with 1 <= I <= K, e.g. 3/8");
  }
  return {index, count};
}

}  // namespace scout::cli

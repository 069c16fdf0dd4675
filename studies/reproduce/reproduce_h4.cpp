// `scout reproduce h4`: H4 under every reading of the paper. With
// --development, the sweep of every reading that is not provably constant on
// the development maps (fire rates, mu, S); without, the final table of the
// reading the sweep chose on the evaluation maps of configs/paper_delta.toml,
// beside today's reading and the paper's delta table.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "results_file.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/learn_model_files.hpp"
#include "scout/experiment/runner.hpp"
#include "scout/experiment/store.hpp"
#include "studies/paper/h4.hpp"

namespace scout::cli {
namespace {

using namespace scout::experiment;
using namespace scout::paper;

struct H4Cli {
  bool development = false;
  bool quick = false;
  std::string reading;
  std::string db;
  int jobs = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  std::string model = defaultH3Model();
  int maps = 0;
  int episodes = 0;
  std::string write_config;
  bool quiet = false;
};

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Ran {
  Report report;
  std::map<std::string, H4FireStats> fires;
  RunSummary run;
  double run_s = 0;
  double fire_s = 0;
  std::size_t failed = 0;
};

Ran runAndCount(const H4Cli& o, const ExperimentConfig& config,
                const std::function<bool(const PlannerSpec&)>& fire_planners = {}) {
  const ResultsFile db(o.db, "scout-reproduce-h4");
  RunOptions options;
  options.db = db.path();
  options.jobs = o.jobs;
  options.progress = o.quiet ? ProgressStyle::None : ProgressStyle::Auto;
  options.log = o.quiet ? nullptr : &std::cerr;
  options.log_is_terminal = isatty(STDERR_FILENO) != 0;
  options.models = &learnModelFiles();
  Ran out;
  auto t0 = std::chrono::steady_clock::now();
  out.run = runExperiment(config, options);
  out.run_s = secondsSince(t0);
  {
    const ResultStore store(db.path(), ResultStore::Mode::ReadOnly);
    out.report = buildReport(store);
  }
  for (const GroupStats& g : out.report.rows) out.failed += g.failed;
  t0 = std::chrono::steady_clock::now();
  out.fires = measureFireRates(config, o.jobs, fire_planners);
  out.fire_s = secondsSince(t0);
  return out;
}

// The config as TOML with the model path relative to the source tree, so the
// file works in any checkout.
void writeConfig(const ExperimentConfig& config, const std::string& header,
                 const std::filesystem::path& path) {
  std::string text = configToToml(config);
  const std::string root = std::filesystem::path(defaultH3Model())
                               .lexically_normal()
                               .parent_path()
                               .parent_path()
                               .string();
  for (std::size_t at = text.find(root + "/"); at != std::string::npos;
       at = text.find(root + "/", at)) {
    text.erase(at, root.size() + 1);
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error("cannot write " + path.string());
  out << header << text;
}

void developmentCommand(const H4Cli& o, int& exit_code) {
  const auto t0 = std::chrono::steady_clock::now();
  H4Sweep sweep;
  if (o.quick) {
    sweep.maps = 3;
    sweep.episodes = 1;
    sweep.deltas = {20};
  }
  if (o.maps > 0) sweep.maps = o.maps;
  if (o.episodes > 0) sweep.episodes = o.episodes;
  const ExperimentConfig config = h4SweepConfig(sweep, o.model);
  if (!o.write_config.empty()) {
    writeConfig(
        config,
        "# H4 under every reading (issue 10): the development sweep of `scout reproduce h4\n"
        "# --development`, written by `scout reproduce h4 --development --write-config`.\n"
        "# Every reading that is not provably constant (configs/README.md lists the\n"
        "# others and why) at delta = 10 .. 30, with H3 (g1: 1:12:1:delta, the shipped\n"
        "# model) and without (g0: 1:12:0:delta), each against the same setting without\n"
        "# H4. Development maps only (base seed 62000001).\n\n",
        o.write_config);
    std::printf("Wrote %s (%zu planners).\n", o.write_config.c_str(), config.planners.size());
    return;
  }
  // Fire rates are reported at delta 20 only, so only those planners are rerun.
  const Ran ran = runAndCount(o, config, [](const PlannerSpec& p) {
    return p.config.frontier.evaluator.weights.delta == 20;
  });
  std::printf(
      "H4 readings, development maps: %d maps of 50 x 50 x %d episodes (base seed %llu, "
      "neither training nor evaluation maps), square sensor r = 3, 4-connected, N = 15, k = 12; "
      "%zu readings x %zu deltas, with H3 (1:12:1:delta, %s) and without (1:12:0:delta).\n\n",
      sweep.maps, sweep.episodes, static_cast<unsigned long long>(sweep.base_seed),
      sweep.readings.size(), sweep.deltas.size(),
      std::filesystem::path(o.model).filename().string().c_str());
  std::printf("Not swept (provably constant or the same decisions as a swept reading):\n\n");
  for (const PocketFilterReading& r : allReadings()) {
    const ReadingVerdict v = classifyReading(r);
    if (v.kind != ReadingVerdict::Kind::Swept) {
      std::printf("- %s: %s\n", readingName(r).c_str(), v.reason.c_str());
    }
  }
  const std::vector<H4SweepRow> rows = h4SweepRows(ran.report, sweep, ran.fires);
  for (const int gamma : {1, 0}) {
    const GroupStats* base = findRow(ran.report, sweep.map_set, "50x50", h4BaselineLabel(gamma));
    std::printf(
        "\n%s (mu without H4: %.1f). S %% against it; fire rates over episode 0 of every "
        "map at delta 20.\n\n",
        gamma == 1 ? "With H3, 1:12:1:delta" : "Without H3, 1:12:0:delta",
        base != nullptr ? base->mu : 0.0);
    std::cout << h4SweepTable(rows, sweep, gamma);
  }
  const PocketFilterReading best = bestReading(rows);
  double best_s = 0;
  for (const H4SweepRow& r : rows) {
    if (r.gamma == 1 && r.reading == best) best_s = r.meanS();
  }
  std::printf(
      "\nBest reading (highest mean S over the deltas at 1:12:1): %s, mean S %+.2f %%.\n"
      "%zu episodes in %.1f s, fire rates (%s) in %.1f s, on %d thread(s); %.1f s in all; "
      "%zu failed episodes%s.\n",
      readingName(best).c_str(), best_s, ran.run.ran, ran.run_s, "episode 0 of every map",
      ran.fire_s, o.jobs, secondsSince(t0), ran.failed,
      o.quick ? "; --quick: 3 maps x 1 episode, delta 20 only; NOT the development design" : "");
  exit_code = ran.failed > 0 ? 1 : 0;
}

void finalCommand(const H4Cli& o, int& exit_code) {
  const auto t0 = std::chrono::steady_clock::now();
  const PocketFilterReading reading =
      o.reading.empty() ? chosenReading() : parseReading(o.reading, "--reading");
  DesignOverrides maps;
  if (o.quick) maps.episodes = 1;
  if (o.maps > 0) maps.maps = o.maps;
  if (o.episodes > 0) maps.episodes = o.episodes;
  maps.model = o.model;
  const ExperimentConfig config = h4FinalConfig(maps, reading);
  const MapSetSpec& set = config.map_sets.at(0);
  const Ran ran = runAndCount(o, config);
  std::printf(
      "H4, final table: %d evaluation maps of 50 x 50 x %d episodes (configs/paper_delta.toml, "
      "base seed %llu), %s (d = 40, T = 1); today's reading (%s) and %s, the reading chosen "
      "on the development maps. S: against the same setting without H4 (1:12:1 with H3, 1:12 "
      "without); the paper's S from its own mu (667 for 1:12:1, d = 40).\n\n",
      set.count, config.episodes, static_cast<unsigned long long>(set.base_seed),
      std::filesystem::path(o.model).filename().string().c_str(),
      readingName(PocketFilterReading{}).c_str(), readingName(reading).c_str());
  std::cout << learnedTable(ran.report, set.name, h4FinalRows(reading));
  std::printf(
      "\nHow often H4 fires (episode 0 of every map):\n\n| planner | fires %% of "
      "candidates | decisions where H4 varies %% | decisions H4 changes %% |\n"
      "|---|---:|---:|---:|\n");
  for (const PlannerSpec& p : config.planners) {
    const auto f = ran.fires.find(p.label);
    if (f == ran.fires.end()) continue;
    std::printf("| %s | %.1f | %.1f | %.1f |\n", p.label.c_str(), f->second.firedShare(),
                f->second.variedShare(), f->second.changedShare());
  }
  std::printf(
      "\n%zu episodes in %.1f s, fire rates in %.1f s, on %d thread(s); %.1f s in all; %zu "
      "failed episodes%s.\n",
      ran.run.ran, ran.run_s, ran.fire_s, o.jobs, secondsSince(t0), ran.failed,
      o.quick ? "; --quick: 28 maps x 1 episode; NOT the paper's design" : "");
  exit_code = ran.failed > 0 ? 1 : 0;
}

}  // namespace

void addReproduceH4Command(CLI::App& reproduce, int& exit_code) {
  auto o = std::make_shared<H4Cli>();
  CLI::App* cmd = reproduce.add_subcommand(
      "h4", "H4 under every reading: the development sweep, or the final table of the chosen one");
  cmd->add_flag("--development", o->development,
                "The sweep of every reading on the development maps (else: the final table)");
  cmd->add_flag("--quick", o->quick, "A small version for tests (seconds)");
  cmd->add_option("--reading", o->reading,
                  "Final table: this reading (MASK.COMBINE.SET.COUNTS.COMPARE) instead of the "
                  "chosen one");
  cmd->add_option("--db", o->db, "Keep the results here (resumable); default: a temporary file");
  cmd->add_option("-j,--jobs", o->jobs, "Worker threads")->capture_default_str();
  cmd->add_option("--model", o->model, "H3 model (d = 40, T = 1)")->capture_default_str();
  cmd->add_option("--maps", o->maps, "Maps (development default 40, final 28)");
  cmd->add_option("--episodes", o->episodes, "Episodes per map (development 3, final 10)");
  cmd->add_option("--write-config", o->write_config,
                  "With --development: write the sweep's config (TOML) here and stop");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress");
  cmd->callback([o, &exit_code] {
    if (o->development) {
      developmentCommand(*o, exit_code);
    } else {
      if (!o->write_config.empty()) {
        throw ParameterError("--write-config", o->write_config, "to be given with --development");
      }
      finalCommand(*o, exit_code);
    }
  });
}

}  // namespace scout::cli

// `scout reproduce params | calibrate`: the paper's parameter-variation table
// (gamma = 0) next to the published numbers, and the search for the
// random-rectangles generator defaults that reproduce it. `scout reproduce
// gamma1 | state-size | horizon | delta | map-sizes`: the learned (H3)
// experiments, building the H3 models they need under a cache folder. The
// designs, the published numbers, the model recipes and the tables are the
// paper study's (studies/paper, scout::paper); this file parses the flags and
// prints.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>
#include <variant>

#include "commands.hpp"
#include "results_file.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/learn_model_files.hpp"
#include "scout/experiment/runner.hpp"
#include "scout/io/atomic_file.hpp"
#include "studies/floorplans/floorplans.hpp"
#include "studies/generalize/generalize.hpp"
#include "studies/optimum/optimum_study.hpp"
#include "studies/paper/beyond.hpp"
#include "studies/paper/calibration.hpp"
#include "studies/paper/comparison.hpp"
#include "studies/paper/designs.hpp"
#include "studies/paper/models.hpp"

namespace scout::cli {
namespace {

using namespace scout::experiment;
using namespace scout::paper;

// Writes the full report into `dir` and says so.
void writeReportAndSay(const Report& report, const std::string& dir,
                       const PlotOptions& plots = {}) {
  const WrittenReport written = writeReport(report, dir, plots);
  std::printf("Report: %zu files in %s%s\n", written.files.size(), dir.c_str(),
              written.plotted ? "" : (" (" + written.plot_message + ")").c_str());
}

int defaultJobs() { return static_cast<int>(std::max(1U, std::thread::hardware_concurrency())); }

StartPolicy parseStart(const std::string& text) {
  if (text == "per-map") return StartPolicy::PerMap;
  if (text == "per-episode") return StartPolicy::PerEpisode;
  throw ParameterError("--start", text, "per-map or per-episode");
}

RunOptions runOptions(const std::filesystem::path& db, int jobs, bool quiet) {
  RunOptions options;
  options.db = db;
  options.jobs = jobs;
  options.progress = quiet ? ProgressStyle::None : ProgressStyle::Auto;
  options.log = quiet ? nullptr : &std::cerr;
  options.log_is_terminal = isatty(STDERR_FILENO) != 0;
  options.models = &learnModelFiles();
  return options;
}

std::vector<double> parseNumbers(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      out.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw ParameterError(option, text, "a comma-separated list of numbers");
    }
  }
  if (out.empty()) throw ParameterError(option, text, "at least one number");
  return out;
}

struct ParamsCli {
  bool quick = false;
  std::string db;
  int jobs = defaultJobs();
  std::string start = "per-map";
  std::uint64_t seed = kParamsEvaluationSeed;
  int maps = 0;
  int episodes = 0;
  std::string out;
  bool check = false;
  bool quiet = false;
};

// The generator parameters of a map set of random rectangles.
const RandomRectanglesParams& rectangles(const MapSetSpec& set) {
  if (!set.generator || !std::holds_alternative<RandomRectanglesParams>(*set.generator)) {
    throw Error("map set " + set.name + " is not of random rectangles");
  }
  return std::get<RandomRectanglesParams>(*set.generator);
}

void paramsCommand(const ParamsCli& o, int& exit_code) {
  DesignOverrides overrides;
  if (o.quick) {
    // Every map of the full design, one episode each: sigma is a map-to-map
    // quantity, so fewer maps would say less than fewer episodes.
    overrides.episodes = 1;
  }
  if (o.maps > 0) overrides.maps = o.maps;
  if (o.episodes > 0) overrides.episodes = o.episodes;
  overrides.base_seed = o.seed;
  overrides.start = parseStart(o.start);
  const ExperimentConfig config = loadDesign(PaperDesign::Params, overrides);
  const MapSetSpec& set = config.map_sets.at(0);
  const ResultsFile db(o.db, "scout-reproduce");
  const auto t0 = std::chrono::steady_clock::now();
  const RunSummary run = runExperiment(config, runOptions(db.path(), o.jobs, o.quiet));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const ResultStore store(db.path(), ResultStore::Mode::ReadOnly);
  const Report report = buildReport(store);
  const std::vector<ReproductionRow> rows = compareWithPaper(report, set.name);
  const RandomRectanglesParams& g = rectangles(set);
  std::printf(
      "Paper, table \"parameter variation\", gamma = 0: %d maps of 50 x 50 x %d episodes, "
      "cost-utility alpha*H1 - beta*H2, N = 15, k = 12, no H4, square sensor r = 3, "
      "4-connected, follow-path, %s starts; maps: rectangles, density in [%.2f, %.2f], "
      "s_max %d, base seed %llu.\n\n",
      set.count, config.episodes, toString(config.world.start), g.density_min, g.density_max,
      g.max_obstacle_size, static_cast<unsigned long long>(set.base_seed));
  std::cout << reproductionTable(rows);
  const auto [mu_error, sigma_error] = worstErrors(rows);
  const bool all = std::all_of(rows.begin(), rows.end(),
                               [](const ReproductionRow& r) { return r.withinTolerance(); });
  std::printf(
      "\nLargest |difference|: mu %.1f %%, sigma %.1f %% (tolerance 5 %% / 30 %%): %s.\n"
      "%zu episodes run in %.1f s on %d thread(s) (%zu already in the database)%s.\n",
      100 * mu_error, 100 * sigma_error,
      all ? "every row within tolerance" : "NOT every row within tolerance", run.ran, seconds,
      o.jobs, run.already_done,
      o.quick ? "; --quick: 1 episode per map, not the paper's design" : "");
  if (!o.out.empty()) {
    writeReportAndSay(report, o.out);
  }
  exit_code = o.check && !all ? 1 : 0;
}

struct CalibrateCli {
  // Around the calibrated defaults (docs/results/paper.md has the wider search).
  std::string density_min = "0.10,0.20,0.30";
  std::string density_max = "0.45";
  std::string max_size = "7";
  int maps = 28;
  int blocks = 4;
  int episodes = 10;
  std::uint64_t seed = kCalibrationSeed;
  std::string start = "per-map";
  std::string db;
  int jobs = defaultJobs();
  bool quiet = false;
};

void calibrateCommand(const CalibrateCli& o) {
  std::vector<int> sizes;
  for (const double s : parseNumbers("--max-size", o.max_size))
    sizes.push_back(static_cast<int>(s));
  Calibration calibration;
  calibration.candidates = calibrationGrid(parseNumbers("--density-min", o.density_min),
                                           parseNumbers("--density-max", o.density_max), sizes);
  calibration.maps = o.maps;
  calibration.blocks = o.blocks;
  calibration.episodes = o.episodes;
  calibration.base_seed = o.seed;
  calibration.start = parseStart(o.start);
  const ExperimentConfig config = calibrationConfig(calibration, loadDesign(PaperDesign::Params));
  const ResultsFile db(o.db, "scout-reproduce");
  RunOptions options = runOptions(db.path(), o.jobs, o.quiet);
  // A calibration database grows as candidates are added to the grid.
  options.extend = true;
  runExperiment(config, options);
  const ResultStore store(db.path(), ResultStore::Mode::ReadOnly);
  const Report report = buildReport(store);
  const std::vector<CalibrationResult> results =
      evaluateCalibration(report, store.results(), calibration);
  std::printf(
      "Calibration: %d block(s) of %d maps x %d episodes per candidate, %s starts, base seeds "
      "%llu .. %llu (the evaluation uses %llu). Pooled over blocks: mu / sigma and the "
      "difference from the paper.\n\n",
      o.blocks, o.maps, o.episodes, o.start.c_str(), static_cast<unsigned long long>(o.seed),
      static_cast<unsigned long long>(o.seed + static_cast<std::uint64_t>(o.blocks) - 1),
      static_cast<unsigned long long>(kParamsEvaluationSeed));
  std::printf("| candidate | score | blocks passing | pass rate |");
  for (const PaperParamsRow& p : kPaperParamsGamma0) {
    std::printf(" %s |", weightLabel(p.alpha, p.beta).c_str());
  }
  std::printf("\n|---|---:|---:|---:|");
  for (std::size_t i = 0; i < kPaperParamsGamma0.size(); ++i) std::printf("---|");
  std::printf("\n");
  const CalibrationResult* best = nullptr;
  for (const CalibrationResult& r : results) {
    std::printf("| %s | %.2f | %d of %d | %.1f %% |", r.candidate.c_str(), r.score,
                r.blocks_passing, o.blocks, 100 * r.pass_rate);
    for (const ReproductionRow& row : r.pooled) {
      std::printf(" %.0f (%+.1f %%) / %.0f (%+.0f %%) |", row.mu, 100 * row.muError(), row.sigma,
                  100 * row.sigmaError());
    }
    std::printf("\n");
    if (best == nullptr || r.score < best->score) {
      best = &r;
    }
  }
  std::printf(
      "\nscore: the worst pooled |difference| as a fraction of its tolerance (5 %% for mu, "
      "30 %% for sigma), <= 1 when every pooled row is within. pass rate: the share of 2000 "
      "random draws of %d of the candidate's maps on which every row is within tolerance. "
      "Best (lowest score): %s.\n",
      o.maps, best->candidate.c_str());
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Options shared by the learned targets.
struct LearnedCli {
  bool quick = false;
  std::string db;
  int jobs = defaultJobs();
  std::string work = defaultReproduceCache();
  std::string model = defaultH3Model();
  int maps = 0;
  int episodes = 0;
  std::string out;
  bool quiet = false;
};

// ensureModel's progress on stderr, unless quiet.
ModelLog modelLog(bool quiet) {
  if (quiet) return {};
  return [](const std::string& line) { std::fprintf(stderr, "reproduce: %s\n", line.c_str()); };
}

DesignOverrides learnedMaps(const LearnedCli& o) {
  DesignOverrides e;
  if (o.quick) {
    // Every map of the full design, one episode each (as `params --quick`).
    e.episodes = 1;
  }
  if (o.maps > 0) e.maps = o.maps;
  if (o.episodes > 0) e.episodes = o.episodes;
  return e;
}

// "28 maps of 50 x 50 x 1 episodes" of a design on one square map set.
std::string squareMaps(const ExperimentConfig& config) {
  const MapSetSpec& set = config.map_sets.at(0);
  return std::to_string(set.count) + " maps of 50 x 50 x " + std::to_string(config.episodes) +
         " episodes";
}

struct RunAndReport {
  RunSummary run;
  double run_seconds = 0;
  Report report;
  Report against;  ///< with every planner against `against_baseline` (when given)
};

// Runs the experiment into `db` (a temporary file when empty) and reports it,
// also against `against_baseline` when that is not empty.
RunAndReport runAndReport(const ExperimentConfig& config, const std::string& db_path, int jobs,
                          bool quiet, const std::string& against_baseline = "") {
  const ResultsFile db(db_path, "scout-reproduce");
  const auto t0 = std::chrono::steady_clock::now();
  RunAndReport out;
  out.run = runExperiment(config, runOptions(db.path(), jobs, quiet));
  out.run_seconds = secondsSince(t0);
  const ResultStore store(db.path(), ResultStore::Mode::ReadOnly);
  out.report = buildReport(store);
  if (!against_baseline.empty()) {
    ReportOptions options;
    options.baseline = against_baseline;
    out.against = buildReport(store, options);
  }
  return out;
}

// "N episodes in X s on J thread(s) (M already in the database); T s in all",
// then `note`.
void printRunLine(const RunSummary& run, double run_s, int jobs,
                  std::chrono::steady_clock::time_point t0, const char* note) {
  std::printf(
      "%zu episodes in %.1f s on %d thread(s) (%zu already in the database); %.1f s in all%s\n",
      run.ran, run_s, jobs, run.already_done, secondsSince(t0), note);
}

// Runs the experiment, prints the table and writes the report when asked.
void runLearned(const LearnedCli& o, const ExperimentConfig& config, const std::string& title,
                const std::vector<LearnedRow>& rows, const std::string& out,
                const std::string& note, std::chrono::steady_clock::time_point t0) {
  const RunAndReport done = runAndReport(config, o.db, o.jobs, o.quiet);
  const RunSummary& run = done.run;
  const double run_s = done.run_seconds;
  const Report& report = done.report;
  std::cout << title << "\n\n" << learnedTable(report, config.map_sets.at(0).name, rows);
  std::printf(
      "\nS: (mu_baseline - mu) / mu_baseline * 100 against the row's baseline, 95 %% interval "
      "over maps (paired). %zu episodes in %.1f s on %d thread(s) (%zu already in the database); "
      "%.1f s in all%s%s.\n",
      run.ran, run_s, o.jobs, run.already_done, secondsSince(t0), note.empty() ? "" : ". ",
      note.c_str());
  if (!out.empty()) {
    writeReportAndSay(report, out);
  }
}

std::string quickNote(const LearnedCli& o, const std::string& what) {
  return o.quick ? "--quick: " + what + "; NOT the paper's design" : "";
}

void gammaOneCommand(const LearnedCli& o) {
  const auto t0 = std::chrono::steady_clock::now();
  DesignOverrides e = learnedMaps(o);
  e.model = o.model;
  const ExperimentConfig config = loadDesign(PaperDesign::GammaOne, e);
  runLearned(o, config,
             "Paper, table \"parameter variation\", gamma = 1 column (and gamma = 0 beside it): " +
                 squareMaps(config) + ", H3 from " +
                 std::filesystem::path(o.model).filename().string() +
                 " (d = " + std::to_string(config.planners[1].model.d) +
                 "; the paper used d = 20 here), no H4.",
             gammaOneRows(), o.out, quickNote(o, "28 maps x 1 episode"), t0);
}

void stateSizeCommand(const LearnedCli& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::filesystem::path dir = std::filesystem::path(o.work) / (o.quick ? "quick" : "full");
  DesignOverrides e = learnedMaps(o);
  std::vector<double> val_mse;
  for (const PaperSweepPoint& p : kPaperStateSizes) {
    const BuiltModel m = ensureModel(
        dir, o.quick ? quickRecipe(p.value, 1) : shippedRecipe(p.value), o.jobs, modelLog(o.quiet));
    e.planner_models["d" + std::to_string(p.value)] = m.path;
    val_mse.push_back(m.val_mse);
  }
  const ExperimentConfig config = loadDesign(PaperDesign::StateSize, e);
  runLearned(o, config,
             "Paper, state size d (1:12:1, T = 1): " + squareMaps(config) + "; models in " +
                 dir.string() + ".",
             stateSizeRows(val_mse), o.out,
             quickNote(o, "models from 8 training maps and 4 epochs, 28 maps x 1 episode"), t0);
}

void horizonCommand(const LearnedCli& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::filesystem::path dir = std::filesystem::path(o.work) / (o.quick ? "quick" : "full");
  DesignOverrides e = learnedMaps(o);
  std::vector<double> val_mse;
  for (const PaperSweepPoint& p : kPaperHorizons) {
    const BuiltModel m = ensureModel(o.quick ? dir : dir / "horizon",
                                     o.quick ? quickRecipe(40, p.value) : horizonRecipe(p.value),
                                     o.jobs, modelLog(o.quiet));
    e.planner_models["T" + std::to_string(p.value)] = m.path;
    val_mse.push_back(m.val_mse);
  }
  const ExperimentConfig config = loadDesign(PaperDesign::Horizon, e);
  runLearned(o, config,
             "Paper, look-ahead T (1:12:1, d = 40): " + squareMaps(config) + "; models in " +
                 dir.string() +
                 ". Our MSE is in label units (cells^2); the paper does not say its units.",
             horizonRows(val_mse), o.out,
             quickNote(o, "models from 8 training maps and 4 epochs, 28 maps x 1 episode"), t0);
}

void deltaCommand(const LearnedCli& o) {
  const auto t0 = std::chrono::steady_clock::now();
  DesignOverrides e = learnedMaps(o);
  e.model = o.model;
  const ExperimentConfig config = loadDesign(PaperDesign::Delta, e);
  runLearned(o, config,
             "Paper, H4 weight delta (1:12:1:delta, d = 40, T = 1): " + squareMaps(config) +
                 " (the delta = 0 paper value is the d = 40 row of the state-size table).",
             deltaRows(), o.out, quickNote(o, "28 maps x 1 episode"), t0);
}

void mapSizesCommand(const LearnedCli& o) {
  const auto t0 = std::chrono::steady_clock::now();
  DesignOverrides e;
  if (o.quick) {
    e.maps = 3;
    e.episodes = 1;
  }
  if (o.maps > 0) e.maps = o.maps;
  if (o.episodes > 0) e.episodes = o.episodes;
  e.model = o.model;
  const ExperimentConfig config = loadDesign(PaperDesign::MapSizes, e);
  // The figure is the point of this experiment, so the report (with
  // s_vs_size.png) is always written.
  const std::string out =
      !o.out.empty()
          ? o.out
          : (std::filesystem::path(o.work) / (o.quick ? "map-sizes-quick" : "map-sizes")).string();
  runLearned(o, config,
             "Paper, map sizes (baseline 1:15, H3 1:12:1, H3 + H4 1:12:1:20): " +
                 std::to_string(config.map_sets.at(0).count) + " maps per side x " +
                 std::to_string(config.episodes) + " episodes, H3 from " +
                 std::filesystem::path(o.model).filename().string() + ".",
             mapSizesRows(), out, quickNote(o, "3 maps per side x 1 episode"), t0);
}

struct BeyondCli {
  bool quick = false;
  std::string db;
  int jobs = defaultJobs();
  std::string config = defaultBeyondConfig().string();
  std::string work = defaultReproduceCache();
  std::string out;
  bool quiet = false;
};

// `reproduce beyond` and `reproduce bound`: configs/beyond.toml, run, tables.
void beyondCommand(const BeyondCli& o, bool bound_only) {
  const auto t0 = std::chrono::steady_clock::now();
  BeyondDesign design;
  design.quick = o.quick;
  design.bound_only = bound_only;
  const ExperimentConfig config = beyondConfig(o.config, design);
  const auto [run, run_s, report, against_nearest] =
      runAndReport(config, o.db, o.jobs, o.quiet, bound_only ? "" : "nearest");
  std::cout << config.name << "\n\n";
  if (bound_only) {
    std::cout << "Clairvoyant one-step rollout over cost-utility 1:15 (random rectangles, "
                 "evaluation seed "
              << kBeyondEvaluationSeed
              << "), S against cost-utility 1:15 on the same maps and episodes:\n\n"
              << boundTable(report, config);
  } else {
    std::cout << "S % against cost-utility 1:15 (and, last column, against the nearest "
                 "frontier), 95 % interval over maps (paired), Wilcoxon p, maps:\n\n"
              << beyondTables(report, against_nearest, config);
  }
  std::cout << "\n";
  printRunLine(run, run_s, o.jobs, t0,
               o.quick ? ". --quick: 1 map per set and size, 1 episode, rollouts cut at 30 steps; "
                         "NOT the design of the README's table"
                       : "");
  if (!bound_only) {
    const std::string out =
        !o.out.empty()
            ? o.out
            : (std::filesystem::path(o.work) / (o.quick ? "beyond-quick" : "beyond")).string();
    writeReportAndSay(report, out, beyondPlotOptions());
  }
}

// `reproduce rooms-confirmation`: configs/beyond_rooms_confirmation.toml, run,
// the table against cost-utility 1:15 and against the nearest frontier.
void roomsConfirmationCommand(const BeyondCli& o) {
  const auto t0 = std::chrono::steady_clock::now();
  BeyondDesign design;
  design.quick = o.quick;
  const ExperimentConfig config = roomsConfirmationConfig(o.config, design);
  const auto [run, run_s, report, against_nearest] =
      runAndReport(config, o.db, o.jobs, o.quiet, "nearest");
  std::cout << config.name << "\n\n"
            << "S % against cost-utility 1:15 and against the nearest frontier, 95 % interval "
               "over maps (paired), Wilcoxon p, (maps):\n\n"
            << roomsConfirmationTable(report, against_nearest, config);
  std::cout << "\n";
  printRunLine(
      run, run_s, o.jobs, t0,
      o.quick ? ". --quick: 1 map, 1 episode; NOT the design of the README's figures" : "");
  const std::string out = !o.out.empty()
                              ? o.out
                              : (std::filesystem::path(o.work) /
                                 (o.quick ? "rooms-confirmation-quick" : "rooms-confirmation"))
                                    .string();
  writeReportAndSay(report, out);
}

// `reproduce floorplans`: configs/floorplans.toml, run, the table.
void floorplansCommand(const BeyondCli& o) {
  const auto t0 = std::chrono::steady_clock::now();
  FloorplansDesign design;
  design.quick = o.quick;
  const ExperimentConfig config = floorplansConfig(o.config, design, learnModelFiles());
  const auto [run, run_s, report, against] = runAndReport(config, o.db, o.jobs, o.quiet);
  const SensorModel& sensor = config.world.sensor;
  std::size_t plans = 0;
  for (const MapSetSpec& s : config.map_sets) plans += s.files.size();
  std::cout << config.name << "\n\n"
            << plans << " HouseExpo plans at "
            << formatNumber(config.map_sets.front().read.resolution) << " m per cell, "
            << config.episodes << " episode(s) per plan (" << toString(config.world.start)
            << " starts), laser: range " << formatNumber(sensor.laser.range) << " cells, fov "
            << formatNumber(sensor.laser.fov) << " degrees, " << sensor.laser.beams
            << " beams. mu and S: 95 % intervals over plans (S paired per plan).\n\n"
            << floorplansTable(report, config);
  printRunLine(
      run, run_s, o.jobs, t0,
      o.quick ? ". --quick: 3 plans, 1 episode each; NOT the design of the README's table" : "");
  const std::string out =
      !o.out.empty()
          ? o.out
          : (std::filesystem::path(o.work) / (o.quick ? "floorplans-quick" : "floorplans"))
                .string();
  writeReportAndSay(report, out);
}

// `reproduce optimum`: configs/optimum.toml with its optimum cache, run, the
// tables of steps / UB and steps / LB, the report and the figure. The results
// stay in the work folder unless --db says otherwise, so a second run computes
// no optimum again.
void optimumCommand(const BeyondCli& o) {
  const auto t0 = std::chrono::steady_clock::now();
  OptimumDesign design;
  design.quick = o.quick;
  const ExperimentConfig config = optimumStudyConfig(o.config, design, learnModelFiles());
  const std::filesystem::path work =
      !o.out.empty() ? std::filesystem::path(o.out)
                     : std::filesystem::path(o.work) / (o.quick ? "optimum-quick" : "optimum");
  std::filesystem::create_directories(work);
  const std::string db = !o.db.empty() ? o.db : (work / "results.sqlite").string();
  const auto [run, run_s, report, against] = runAndReport(config, db, o.jobs, o.quiet);
  std::cout << config.name << "\n\n"
            << "Every planner against the offline optimum of its map and start (LB <= OPT <= "
               "UB, docs/optimum.md), "
            << config.episodes << " episode(s) per map, optimum time limit "
            << formatNumber(config.optimum.time_limit_s) << " s per map.\n\n"
            << optimumTable(report, config) << "\n";
  std::printf("optimum: %zu computed, %zu cached, %.1f s\n", run.optima_computed, run.optima_cached,
              run.optimum_s);
  printRunLine(run, run_s, o.jobs, t0,
               o.quick ? ". --quick: 2 maps of 20 x 20 per family, 1 episode; NOT the design of "
                         "the README's table"
                       : "");
  writeReportAndSay(report, (work / "report").string());
  io::writeFileAtomically(work / "optimum.csv", optimumCsv(report, config));
  io::writeFileAtomically(work / "optimum.md",
                          "# " + config.name + "\n\n" + optimumTable(report, config));
  const std::string why = runPlotScript(
      "plot_optimum.py",
      {(work / "optimum.csv").string(), (work / "optimum.png").string(), "--title", config.name});
  std::cout << "wrote " << (work / "optimum.md").string() << ", " << (work / "optimum.csv").string()
            << (why.empty() ? " and " + (work / "optimum.png").string()
                            : " (no figure: " + why + ")")
            << "\n";
}

struct GeneralizeCli {
  bool development = false;
  bool quick = false;
  int jobs = defaultJobs();
  std::string config = defaultGeneralizeConfig().string();
  std::string work;
  bool extend = false;
  bool quiet = false;
};

// `reproduce generalize`: every world of configs/generalize.toml, run into one
// database each, the tables by steps and by travel, the CSV and the figure.
void generalizeCommand(const GeneralizeCli& o) {
  const auto t0 = std::chrono::steady_clock::now();
  GeneralizeDesign design;
  design.development = o.development;
  design.quick = o.quick;
  const std::vector<GeneralizeWorld> worlds = generalizeWorlds(o.config, design, learnModelFiles());
  const std::string mode =
      std::string(o.development ? "development" : "evaluation") + (o.quick ? ", --quick" : "");
  const std::filesystem::path work =
      !o.work.empty() ? std::filesystem::path(o.work)
                      : std::filesystem::path(defaultReproduceCache()) /
                            ("generalize-" + std::string(o.development ? "dev" : "eval") +
                             (o.quick ? "-quick" : ""));
  RunOptions options = runOptions("", o.jobs, o.quiet);
  options.extend = o.extend;
  const GeneralizeResult result = runGeneralize(worlds, work, options);
  const std::string steps = generalizeTables(result.steps, ReportMetric::Steps);
  const std::string travel = generalizeTables(result.travel, ReportMetric::Travel);
  std::cout << "generalize (" << mode << " maps): " << worlds.size() << " worlds\n\nBy steps:\n\n"
            << steps << "\nBy travel distance:\n\n"
            << travel << "\n";
  std::printf(
      "%zu episodes in %.1f s on %d thread(s) (%zu already in the databases); %.1f s in "
      "all%s\n",
      result.ran, result.seconds, o.jobs, result.already_done, secondsSince(t0),
      o.quick ? ". --quick: 2 maps per cell; NOT the design of the README's table" : "");
  io::writeFileAtomically(work / "generalize.md", "# generalize (" + mode +
                                                      " maps)\n\nBy steps:\n\n" + steps +
                                                      "\nBy travel distance:\n\n" + travel);
  io::writeFileAtomically(work / "generalize_steps.csv", generalizeCsv(result.steps));
  io::writeFileAtomically(work / "generalize_travel.csv", generalizeCsv(result.travel));
  const std::string why = runPlotScript(
      "plot_generalize.py", {(work / "generalize_steps.csv").string(),
                             (work / "generalize.png").string(), "--title", "generalize, " + mode});
  std::cout << "wrote " << (work / "generalize.md").string() << ", the CSVs"
            << (why.empty() ? " and " + (work / "generalize.png").string()
                            : " (no figure: " + why + ")")
            << "\n";
}

void addBeyondOptions(CLI::App& cmd, BeyondCli& o) {
  cmd.add_flag("--quick", o.quick, "1 map per set and size, 1 episode, short rollouts (tests)");
  cmd.add_option("--db", o.db, "Keep the results here (resumable); default: a temporary file");
  cmd.add_option("-j,--jobs", o.jobs, "Worker threads")->capture_default_str();
  cmd.add_option("--config", o.config, "The experiment")->capture_default_str();
  cmd.add_option("--work", o.work, "Folder of the report when --out is not given")
      ->capture_default_str();
  cmd.add_option("--out", o.out, "Write the full report (tables, s_vs_size plot) here");
  cmd.add_flag("-q,--quiet", o.quiet, "No progress");
}

void addLearnedOptions(CLI::App& cmd, LearnedCli& o) {
  cmd.add_flag("--quick", o.quick, "A small version for tests (under 3 minutes)");
  cmd.add_option("--db", o.db, "Keep the results here (resumable); default: a temporary file");
  cmd.add_option("-j,--jobs", o.jobs, "Worker threads")->capture_default_str();
  cmd.add_option("--work", o.work,
                 "Cache folder: datasets and models it builds, the map-sizes report")
      ->capture_default_str();
  cmd.add_option("--model", o.model, "H3 model (d = 40, T = 1)")->capture_default_str();
  cmd.add_option("--maps", o.maps, "Evaluation maps (per side for map-sizes)");
  cmd.add_option("--episodes", o.episodes, "Episodes per map");
  cmd.add_option("--out", o.out, "Also write the full report (tables, plots) here");
  cmd.add_flag("-q,--quiet", o.quiet, "No progress");
}

}  // namespace

void addReproduceCommand(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("reproduce", "The paper's experiments next to its numbers");
  cmd->require_subcommand(1);

  auto p = std::make_shared<ParamsCli>();
  CLI::App* params = cmd->add_subcommand(
      "params", "Parameter variation, gamma = 0: 28 maps x 10 episodes, alpha:beta 3:1 .. 1:20");
  params->add_flag("--quick", p->quick, "1 episode per map (a smoke test, well under 2 minutes)");
  params->add_option("--db", p->db, "Keep the results here (resumable); default: a temporary file");
  params->add_option("-j,--jobs", p->jobs, "Worker threads")->capture_default_str();
  params->add_option("--start", p->start, "per-map (SPEC default) or per-episode")
      ->capture_default_str();
  params->add_option("--seed", p->seed, "Base seed of the maps")->capture_default_str();
  params->add_option("--maps", p->maps, "Number of maps (default 28)");
  params->add_option("--episodes", p->episodes, "Episodes per map (default 10, --quick 1)");
  params->add_option("--out", p->out, "Also write the full report (tables, plots) here");
  params->add_flag("--check", p->check, "Exit with status 1 unless every row is within tolerance");
  params->add_flag("-q,--quiet", p->quiet, "No progress");
  params->callback([p, &exit_code] { paramsCommand(*p, exit_code); });

  auto c = std::make_shared<CalibrateCli>();
  CLI::App* calibrate = cmd->add_subcommand(
      "calibrate",
      "Search random-rectangles parameters that reproduce the parameter-variation table");
  calibrate->add_option("--density-min", c->density_min, "Candidates for density_min")
      ->capture_default_str();
  calibrate->add_option("--density-max", c->density_max, "Candidates for density_max")
      ->capture_default_str();
  calibrate->add_option("--max-size", c->max_size, "Candidates for max_obstacle_size")
      ->capture_default_str();
  calibrate->add_option("--maps", c->maps, "Maps per block")->capture_default_str();
  calibrate->add_option("--blocks", c->blocks, "Disjoint map blocks per candidate")
      ->capture_default_str();
  calibrate->add_option("--episodes", c->episodes, "Episodes per map")->capture_default_str();
  calibrate
      ->add_option("--seed", c->seed,
                   "Base seed of block 1 (keep the blocks apart from the evaluation seed)")
      ->capture_default_str();
  calibrate->add_option("--start", c->start, "per-map or per-episode")->capture_default_str();
  calibrate->add_option("--db", c->db, "Keep the results here (resumable, extended per grid)");
  calibrate->add_option("-j,--jobs", c->jobs, "Worker threads")->capture_default_str();
  calibrate->add_flag("-q,--quiet", c->quiet, "No progress");
  calibrate->callback([c, &exit_code] {
    calibrateCommand(*c);
    exit_code = 0;
  });

  const auto learned = [&](const char* name, const char* help, void (*command)(const LearnedCli&)) {
    auto o = std::make_shared<LearnedCli>();
    CLI::App* sub = cmd->add_subcommand(name, help);
    addLearnedOptions(*sub, *o);
    sub->callback([o, command, &exit_code] {
      command(*o);
      exit_code = 0;
    });
  };
  learned("gamma1", "Parameter variation, gamma = 1 column (H3, shipped model)", gammaOneCommand);
  learned("state-size", "H3 state size d = 20 / 30 / 40 (builds the models)", stateSizeCommand);
  learned("horizon", "H3 look-ahead T = 1 / 2 / 3 with validation MSE (builds the models)",
          horizonCommand);
  learned("delta", "H4 weight delta = 10 .. 30 with H3", deltaCommand);
  learned("map-sizes", "S for L = 50 / 75 / 100 / 150 with H3 and H3 + H4, table and plot",
          mapSizesCommand);

  for (const bool bound_only : {false, true}) {
    auto o = std::make_shared<BeyondCli>();
    CLI::App* sub = cmd->add_subcommand(
        bound_only ? "bound" : "beyond",
        bound_only ? "The clairvoyant rollout bound against cost-utility at L = 50 .. 150"
                   : "Beyond the paper: bound, rollout, learned and paper planners, 3 map "
                     "families, L = 50 .. 150");
    addBeyondOptions(*sub, *o);
    sub->callback([o, bound_only, &exit_code] {
      beyondCommand(*o, bound_only);
      exit_code = 0;
    });
  }
  // A config-driven target with the beyond options: its default config and command.
  const auto withConfig = [&](const char* name, const char* help,
                              const std::filesystem::path& config,
                              void (*command)(const BeyondCli&)) {
    auto o = std::make_shared<BeyondCli>();
    o->config = config.string();
    CLI::App* sub = cmd->add_subcommand(name, help);
    addBeyondOptions(*sub, *o);
    sub->callback([o, command, &exit_code] {
      command(*o);
      exit_code = 0;
    });
  };
  withConfig("rooms-confirmation",
             "The confirmatory run: learned against the nearest frontier on 400 rooms maps of 150",
             defaultRoomsConfirmationConfig(), roomsConfirmationCommand);
  withConfig("floorplans",
             "HouseExpo floor plans with a 4 m laser: every planner against cost-utility 1:15",
             defaultFloorplansConfig(), floorplansCommand);
  withConfig("optimum",
             "How far from optimal: steps / UB and steps / LB of every planner, L = 30 .. 100 "
             "and rooms",
             defaultOptimumConfig(), optimumCommand);
  auto g = std::make_shared<GeneralizeCli>();
  CLI::App* generalize = cmd->add_subcommand(
      "generalize",
      "Every family x sensor cell: learned and bound against the cell's best classic planner");
  generalize->add_flag("--development", g->development,
                       "Development maps (every choice is made here), not evaluation maps");
  generalize->add_flag("--quick", g->quick, "2 maps per cell (tests)");
  generalize->add_option("-j,--jobs", g->jobs, "Worker threads")->capture_default_str();
  generalize->add_option("--config", g->config, "The design")->capture_default_str();
  generalize->add_option("--work", g->work,
                         "Folder of the databases (one per world, resumable) and the report");
  generalize->add_flag("--extend", g->extend,
                       "Add the jobs of planners new to the design to the databases in --work, "
                       "keeping their results (as `experiment run --extend`)");
  generalize->add_flag("-q,--quiet", g->quiet, "No progress");
  generalize->callback([g, &exit_code] {
    generalizeCommand(*g);
    exit_code = 0;
  });
  addReproduceH4Command(*cmd, exit_code);
}

}  // namespace scout::cli

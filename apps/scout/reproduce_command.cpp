// `scout reproduce params | calibrate`: the paper's parameter-variation table
// (gamma = 0) next to the published numbers, and the search for the
// random-rectangles generator defaults that reproduce it.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/paper.hpp"
#include "scout/experiment/runner.hpp"

namespace scout::cli {
namespace {

using namespace scout::experiment;

int defaultJobs() { return static_cast<int>(std::max(1U, std::thread::hardware_concurrency())); }

StartPolicy parseStart(const std::string& text) {
  if (text == "per-map") return StartPolicy::PerMap;
  if (text == "per-episode") return StartPolicy::PerEpisode;
  throw ParameterError("--start", text, "per-map or per-episode");
}

// A results database: the one asked for, else a temporary file removed on exit.
class Database {
 public:
  explicit Database(const std::string& path) : path_(path), temporary_(path.empty()) {
    if (temporary_) {
      path_ = std::filesystem::temp_directory_path() /
              ("scout-reproduce-" + std::to_string(::getpid()) + ".sqlite");
      removeFiles();
    }
  }
  ~Database() {
    if (temporary_) removeFiles();
  }
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  void removeFiles() const {
    std::error_code ec;
    for (const char* suffix : {"", "-wal", "-shm"}) {
      std::filesystem::remove(path_.string() + suffix, ec);
    }
  }
  std::filesystem::path path_;
  bool temporary_;
};

RunOptions runOptions(const std::filesystem::path& db, int jobs, bool quiet) {
  RunOptions options;
  options.db = db;
  options.jobs = jobs;
  options.progress = quiet ? ProgressStyle::None : ProgressStyle::Auto;
  options.log = quiet ? nullptr : &std::cerr;
  options.log_is_terminal = isatty(STDERR_FILENO) != 0;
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

void paramsCommand(const ParamsCli& o, int& exit_code) {
  ParamsExperiment e;
  if (o.quick) {
    // Every map of the full design, one episode each: sigma is a map-to-map
    // quantity, so fewer maps would say less than fewer episodes.
    e.episodes = 1;
  }
  if (o.maps > 0) e.maps = o.maps;
  if (o.episodes > 0) e.episodes = o.episodes;
  e.base_seed = o.seed;
  e.start = parseStart(o.start);
  const ExperimentConfig config = paramsExperimentConfig(e);
  const Database db(o.db);
  const auto t0 = std::chrono::steady_clock::now();
  const RunSummary run = runExperiment(config, runOptions(db.path(), o.jobs, o.quiet));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const ResultStore store(db.path(), ResultStore::Mode::ReadOnly);
  const Report report = buildReport(store);
  const std::vector<ReproductionRow> rows = compareWithPaper(report, e.map_set);
  const RandomRectanglesParams& g = e.generator;
  std::printf(
      "Paper, table \"parameter variation\", gamma = 0: %d maps of 50 x 50 x %d episodes, "
      "cost-utility alpha*H1 - beta*H2, N = 15, k = 12, no H4, square sensor r = 3, "
      "4-connected, follow-path, %s starts; maps: rectangles, density in [%.2f, %.2f], "
      "s_max %d, base seed %llu.\n\n",
      e.maps, e.episodes, toString(e.start), g.density_min, g.density_max, g.max_obstacle_size,
      static_cast<unsigned long long>(e.base_seed));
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
    const WrittenReport written = writeReport(report, o.out);
    std::printf("Report: %zu files in %s%s\n", written.files.size(), o.out.c_str(),
                written.plotted ? "" : (" (" + written.plot_message + ")").c_str());
  }
  exit_code = o.check && !all ? 1 : 0;
}

struct CalibrateCli {
  // Around the calibrated defaults (configs/README.md has the wider search).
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
  const ExperimentConfig config = calibrationConfig(calibration);
  const Database db(o.db);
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
}

}  // namespace scout::cli

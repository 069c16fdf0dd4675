// `scout run`: one episode (or two planners side by side with --compare) on a
// map file or a generated map, with a live progress line and files to look at.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "episode_output.hpp"
#include "map_options.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/jobs.hpp"
#include "scout/grid/map_generator_json.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/io/map_file.hpp"
#include "scout/learn/cost_to_go_model.hpp"
#include "scout/learn/model.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "scout/viz/episode_frame.hpp"
#include "scout/world/sensor_json.hpp"

namespace scout::cli {
namespace {

constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

struct RunOptions {
  MapOptions map;
  std::string map_file;
  std::uint64_t seed = 1;
  std::uint64_t episode_seed = 0;
  bool episode_seed_given = false;
  std::string start;
  std::string planner = "paper";
  std::vector<std::string> compare;
  double alpha = kUnset, beta = kUnset, gamma = kUnset, delta = kUnset;
  int n = 15;
  int k = 12;
  std::string filter_mask = "current";
  std::string filter_combine = "any";
  std::string filter_set = "all";
  std::string filter_counts = "explored";
  std::string filter_compare = "ge";
  std::string filter_reading;  ///< all five at once; "" = the single flags
  bool reference = false;
  int radius = 3;
  std::string sensor = "square";
  bool occlusion = false;
  LaserParams laser;
  double range_m = 0;  ///< laser range [m]; 0 = --range [cells]
  io::MapReadOptions read;
  int connectivity = 4;
  std::string replan = "follow";
  std::int64_t max_steps = 0;
  std::string out;
  std::string snapshots = "0,c25,c50,c75,end";
  bool no_overlay = false;
  int scale = 0;
  bool no_gif = false;
  int gif_every = 0;
  bool quiet = false;
  std::string model;
  bool no_model = false;
  int state_size = 0;
  LookaheadParams lookahead;
};

// The run's model: H3 for the paper planner, or the learned planner's
// cost-to-go model.
struct RunModel {
  std::unique_ptr<FutureReturnModel> model;
  std::string path;
  int d = 0;  // H3 state size; 0 for a cost-to-go model
};

// The H3 model of the run: --model, or for the paper planner (unless --gamma
// or --no-model says otherwise) the shipped default, so that "paper" is the
// paper's full planner, 1:12:1:20. Loaded and checked before any episode.
RunModel loadRunModel(const RunOptions& o, const std::vector<std::string>& names) {
  const bool learned = std::find(names.begin(), names.end(), "learned") != names.end();
  RunModel out;
  out.path = o.model;
  if (out.path.empty() && learned && std::filesystem::exists(SCOUT_DEFAULT_COST_TO_GO_MODEL)) {
    out.path = SCOUT_DEFAULT_COST_TO_GO_MODEL;
  }
  if (out.path.empty() && !learned && !o.no_model && std::isnan(o.gamma) &&
      std::find(names.begin(), names.end(), "paper") != names.end() &&
      std::filesystem::exists(SCOUT_DEFAULT_MODEL)) {
    out.path = SCOUT_DEFAULT_MODEL;
  }
  if (out.path.empty()) return out;
  if (learned) {
    out.model = learn::CostToGoModel::load(out.path);
    return out;
  }
  auto h3 = learn::loadModel(out.path, {o.state_size, 1});
  out.d = h3->d();
  out.model = std::move(h3);
  return out;
}

// Records what the pictures need and prints a live progress line on a terminal.
class RunObserver final : public EpisodeObserver {
 public:
  RunObserver(std::string label, bool live) : label_(std::move(label)), live_(live) {}

  void onDecision(const Decision& decision, const Belief&, Cell, std::int64_t step) override {
    DecisionTrace& trace = decisions.emplace_back();
    trace.step = step;
    trace.sampled = decision.sampled;
    if (const Candidate* best = decision.best()) trace.path = best->path;
  }
  void onStep(const Belief& belief, Cell, std::int64_t step, std::size_t covered,
              std::size_t coverable) override {
    explored.push_back(belief.exploredCount());
    if (!live_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_print_ < std::chrono::milliseconds(100) && covered < coverable) return;
    last_print_ = now;
    std::fprintf(stderr, "\r%s: step %lld, coverage %.1f %% of %zu cells, %zu decisions   ",
                 label_.c_str(), static_cast<long long>(step),
                 coverable == 0
                     ? 100.0
                     : 100.0 * static_cast<double>(covered) / static_cast<double>(coverable),
                 coverable, decisions.size());
  }
  void onEnd(const Belief&, Cell, const EpisodeRecord&) override {
    if (live_) std::fputc('\n', stderr);
  }

  std::vector<DecisionTrace> decisions;
  std::vector<std::size_t> explored;

 private:
  std::string label_;
  bool live_;
  std::chrono::steady_clock::time_point last_print_{};
};

PlannerConfig plannerConfig(const RunOptions& o, const std::string& name, bool have_model) {
  PlannerConfig config = defaultPlannerConfig(name);
  config.lookahead = o.lookahead;
  HeuristicWeights& w = config.frontier.evaluator.weights;
  if (have_model && name == "paper") w.gamma = 1;
  if (!std::isnan(o.alpha)) w.alpha = o.alpha;
  if (!std::isnan(o.beta)) w.beta = o.beta;
  if (!std::isnan(o.gamma)) w.gamma = o.gamma;
  if (!std::isnan(o.delta)) w.delta = o.delta;
  config.frontier.sampling = {o.n, o.k};
  EvaluatorParams& e = config.frontier.evaluator;
  e.filter_mask = parsePocketFilterMask(o.filter_mask, "--filter-mask");
  e.filters.combine = parsePocketFilterCombine(o.filter_combine, "--filter-combine");
  e.filters.set = parsePocketFilterSet(o.filter_set, "--filter-set");
  e.filters.counts = parsePocketFilterCounts(o.filter_counts, "--filter-counts");
  e.filters.compare = parsePocketFilterCompare(o.filter_compare, "--filter-compare");
  if (!o.filter_reading.empty()) {
    const PocketFilterReading r = parseReading(o.filter_reading, "--filter-reading");
    e.filter_mask = r.mask;
    e.filters.combine = r.combine;
    e.filters.set = r.set;
    e.filters.counts = r.counts;
    e.filters.compare = r.compare;
  }
  config.frontier.evaluator.connectivity =
      o.connectivity == 8 ? Connectivity::Eight : Connectivity::Four;
  config.frontier.reference = o.reference;
  config.validate();
  return config;
}

nlohmann::ordered_json plannerJson(const PlannerConfig& c, const RunModel& model) {
  nlohmann::ordered_json j;
  j["name"] = c.name;
  if (c.name != "nearest") {
    const HeuristicWeights& w = c.frontier.evaluator.weights;
    j["alpha"] = w.alpha;
    j["beta"] = w.beta;
    j["gamma"] = w.gamma;
    j["delta"] = w.delta;
    j["N"] = c.frontier.sampling.n;
    j["k"] = c.frontier.sampling.k;
    j["filter_mask"] = toString(c.frontier.evaluator.filter_mask);
    const PocketFilterParams& f = c.frontier.evaluator.filters;
    j["filter_combine"] = toString(f.combine);
    j["filter_set"] = toString(f.set);
    j["filter_counts"] = toString(f.counts);
    j["filter_compare"] = toString(f.compare);
    j["filter_sizes"] = c.frontier.evaluator.filters.sizes;
    j["filter_thresholds"] = c.frontier.evaluator.filters.thresholds;
    j["reference_evaluation"] = c.frontier.reference;
    if (w.gamma != 0 && model.model != nullptr) {
      j["h3_model"] = model.path;
      if (model.d != 0) j["h3_model_d"] = model.d;
    }
    if (c.isLookahead())
      j["lookahead"] = nlohmann::ordered_json::parse(experiment::lookaheadParamsJson(c));
  }
  return j;
}

void printSummary(const std::string& name, const EpisodeRecord& r) {
  std::cout << name << ": " << (r.success ? "coverage complete" : "FAILED: " + r.failure) << '\n'
            << "  steps " << r.steps << ", decisions " << r.decisions << ", replans " << r.replans
            << ", fallbacks " << r.fallbacks << '\n'
            << "  coverage " << 100.0 * r.coverage() << " % of C = " << r.coverable
            << " cells; steps to 90/95/99/100 %: " << r.steps_to[0] << " / " << r.steps_to[1]
            << " / " << r.steps_to[2] << " / " << r.steps_to[3] << '\n'
            << "  wall time " << r.wall_time_s * 1e3 << " ms, " << r.meanDecisionTimeUs()
            << " us per decision\n";
}

struct PlannedRun {
  PlannerConfig config;
  EpisodeRecord record;
  std::unique_ptr<RunObserver> observer;
};

// Rows at the same steps for every planner (a quarter, half and three quarters
// of the shorter episode, then each one's end), one column per planner.
viz::Image compareFigure(const OccupancyGrid& truth, const std::vector<PlannedRun>& runs,
                         const SensorModel& sensor, int scale) {
  std::int64_t shortest = runs.front().record.steps;
  for (const PlannedRun& r : runs) shortest = std::min(shortest, r.record.steps);
  const std::vector<std::int64_t> rows{shortest / 4, shortest / 2, 3 * shortest / 4, -1};
  const viz::Rgb background{40, 40, 40};
  const viz::Rgb ink{255, 255, 255};
  std::vector<viz::Image> columns;
  for (const PlannedRun& run : runs) {
    const EpisodeOutput out{truth, run.record, run.observer->decisions, run.observer->explored,
                            sensor};
    std::vector<viz::Image> cells;
    for (const std::int64_t row : rows) {
      const std::int64_t step = row < 0 ? run.record.steps : row;
      const double pct = run.record.coverable == 0
                             ? 100.0
                             : 100.0 * run.record.covered[static_cast<std::size_t>(step)] /
                                   static_cast<double>(run.record.coverable);
      std::ostringstream title;
      title.precision(3);
      title << run.config.name << (row < 0 ? " END" : "") << " STEP " << step << " " << pct << "%";
      cells.push_back(
          viz::withTitle(renderSnapshot(out, step, false, scale), title.str(), background, ink, 1));
    }
    // Stack the rows: hconcat of one column at a time, transposed by building a
    // tall image directly.
    int height = 0;
    int width = 0;
    for (const viz::Image& c : cells) {
      height += c.height() + 6;
      width = std::max(width, c.width());
    }
    viz::Image column(width, height, background);
    int y = 0;
    for (const viz::Image& c : cells) {
      for (int yy = 0; yy < c.height(); ++yy)
        for (int x = 0; x < c.width(); ++x) column(Cell{x, y + yy}) = c(Cell{x, yy});
      y += c.height() + 6;
    }
    columns.push_back(std::move(column));
  }
  return viz::hconcat(columns, 8, background);
}

void run(const RunOptions& o, int& exit_code) {
  // The world.
  OccupancyGrid truth;
  nlohmann::ordered_json map_json;
  double map_resolution = 0;  // [m / cell], 0 when the map has none
  if (!o.map_file.empty()) {
    const io::MapFile file = io::readMap(o.map_file, o.read);
    truth = io::toTruth(file.cells);
    const std::string ext = std::filesystem::path(o.map_file).extension().string();
    if (ext == ".yaml" || ext == ".yml" || ext == ".json") map_resolution = file.ros.resolution;
    map_json["file"] = o.map_file;
    if (ext == ".json") map_json["resolution"] = o.read.resolution;
  } else {
    const MapGeneratorParams params = toGeneratorParams(o.map);
    truth = generateMap(params, o.seed);
    map_json = mapGeneratorJson(params);
  }
  map_json["seed"] = o.seed;
  map_json["width"] = truth.width();
  map_json["height"] = truth.height();
  std::optional<Cell> start = parseCellOption("--start", o.start);
  const bool start_given = start.has_value();
  if (!start) start = drawStartCell(truth, deriveSeed(o.seed, kStartCellSalt));
  if (!start) throw Error("the map has no free cell to start from");

  EpisodeParams ep;
  ep.sensor.shape = parseSensorShape(o.sensor);
  ep.sensor.radius = o.radius;
  ep.sensor.occlusion = o.occlusion;
  ep.sensor.laser = o.laser;
  if (o.range_m != 0) {
    if (map_resolution == 0) {
      throw ParameterError("--range-m", formatNumber(o.range_m),
                           "a map with a resolution (a ROS .yaml or HouseExpo .json --map); "
                           "give --range in cells otherwise");
    }
    ep.sensor.laser.range = o.range_m / map_resolution;
  }
  ep.connectivity = o.connectivity == 8 ? Connectivity::Eight : Connectivity::Four;
  ep.mode = parseExecutionMode(o.replan);
  ep.max_steps = o.max_steps;
  ep.seed = o.episode_seed_given ? o.episode_seed : o.seed;
  ep.validate();

  PictureOptions pictures;
  pictures.snapshots = parseSnapshotSpecs(o.snapshots);
  pictures.overlay = !o.no_overlay;
  pictures.scale = o.scale;
  pictures.gif = !o.no_gif;
  pictures.gif_every = o.gif_every;
  requireInRange("--scale", pictures.scale, 0, 64);
  requireInRange("--gif-every", pictures.gif_every, 0, 1 << 30);

  std::vector<std::string> names =
      o.compare.empty() ? std::vector<std::string>{o.planner} : o.compare;
  const RunModel model = loadRunModel(o, names);
  std::vector<PlannedRun> runs;
  for (const std::string& name : names) {
    runs.push_back({plannerConfig(o, name, model.model != nullptr), {}, nullptr});
  }

  const bool live = !o.quiet && isatty(STDERR_FILENO);
  bool all_succeeded = true;
  for (PlannedRun& r : runs) {
    auto planner =
        makeExplorationPlanner(r.config, ep.sensor, PlannerResources{model.model.get(), &truth});
    r.observer = std::make_unique<RunObserver>(r.config.name, live);
    r.record = runEpisode(truth, *start, *planner, ep, r.observer.get());
    if (!o.quiet) printSummary(r.config.name, r.record);
    all_succeeded = all_succeeded && r.record.success;
  }

  if (!o.out.empty()) {
    for (const PlannedRun& r : runs) {
      nlohmann::ordered_json params;
      params["scout_version"] = "0.1.0";
      params["map"] = map_json;
      params["start"] = {start->x, start->y};
      params["start_rule"] = start_given ? "given" : "largest 4-connected component, map seed";
      params["episode_seed"] = ep.seed;
      params["planner"] = plannerJson(r.config, model);
      params["sensor"] = sensorJson(ep.sensor);
      if (map_resolution != 0) params["map_resolution"] = map_resolution;
      params["connectivity"] = o.connectivity;
      params["replan"] = toString(ep.mode);
      params["max_steps"] =
          ep.max_steps != 0 ? ep.max_steps : std::int64_t{20} * truth.width() * truth.height();
      const std::filesystem::path dir = runs.size() == 1
                                            ? std::filesystem::path(o.out)
                                            : std::filesystem::path(o.out) / r.config.name;
      const EpisodeOutput out{truth, r.record, r.observer->decisions, r.observer->explored,
                              ep.sensor};
      const auto written = writeEpisodeFiles(dir, out, pictures, params);
      if (!o.quiet)
        std::cout << "  wrote " << written.size() << " files to " << dir.string() << '\n';
    }
    if (runs.size() > 1) {
      const int scale = o.scale > 0 ? o.scale : automaticScale(truth, 300);
      const auto path = std::filesystem::path(o.out) / "compare.png";
      viz::writePng(path, compareFigure(truth, runs, ep.sensor, scale));
      if (!o.quiet) std::cout << "wrote " << path.string() << '\n';
    }
  }
  exit_code = all_succeeded ? 0 : 1;
}

}  // namespace

void addRunCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run one exploration episode and write what happened");
  cmd->add_option("--map", o->map_file,
                  "Map file (.png, .pgm, .map, .yaml, .json); default: generate one")
      ->check(CLI::ExistingFile);
  addReadOptions(*cmd, o->read);
  addMapOptions(*cmd, o->map);
  cmd->add_option("--seed", o->seed,
                  "Map seed (also the start cell's and, by default, the episode's)")
      ->capture_default_str();
  cmd->add_option("--episode-seed", o->episode_seed, "Seed of the episode's frontier sampling")
      ->each([o](const std::string&) { o->episode_seed_given = true; });
  cmd->add_option("--start", o->start, "Start cell X,Y (default: drawn by the start-cell rule)");
  cmd->add_option("--planner", o->planner,
                  "paper, cost-utility, max-gain, nearest, bound, rollout or learned")
      ->capture_default_str();
  cmd->add_option("--compare", o->compare, "Run these planners on the same map and start")
      ->expected(2, 8);
  cmd->add_option("--alpha", o->alpha, "Weight of H1 (newly explored cells)");
  cmd->add_option("--beta", o->beta, "Weight of H2 (path length)");
  cmd->add_option("--gamma", o->gamma, "Weight of H3 (learned future return; needs a model)");
  cmd->add_option("--delta", o->delta, "Weight of H4 (pocket filters)");
  cmd->add_option(
         "--model", o->model,
         "H3 model (scout's or TorchScript); default for paper: the shipped model, gamma 1")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--no-model", o->no_model, "Do not load the shipped H3 model (paper: gamma 0)");
  cmd->add_option("--state-size", o->state_size,
                  "H3 state size d the model must have (0: the model card's)")
      ->capture_default_str();
  cmd->add_option("-N,--N", o->n, "Frontier points per decision")->capture_default_str();
  cmd->add_option("-k,--k", o->k, "Of which the nearest k")->capture_default_str();
  CLI::Option* reading =
      cmd->add_option("--filter-reading", o->filter_reading,
                      "All five H4 options at once, MASK.COMBINE.SET.COUNTS.COMPARE; the best on "
                      "development maps: temp.any.larger.explored.ge (configs/README.md)");
  cmd->add_option("--filter-mask", o->filter_mask,
                  "H4 reads: current, temp (temp_mask) or temp-without-point")
      ->capture_default_str();
  cmd->add_option("--filter-combine", o->filter_combine,
                  "H4 = any filter fires, all fire, their count, or count / filters in use: "
                  "any, all, count, fraction")
      ->capture_default_str();
  cmd->add_option("--filter-set", o->filter_set,
                  "H4 filters: all three, or larger (only those larger than the footprint)")
      ->capture_default_str();
  cmd->add_option("--filter-counts", o->filter_counts,
                  "A window cell counts when explored, or free (explored and not occupied)")
      ->capture_default_str();
  cmd->add_option("--filter-compare", o->filter_compare,
                  "A filter fires at sum >= xi (ge) or sum > xi (gt, the paper's words)")
      ->capture_default_str();
  for (const char* single : {"--filter-mask", "--filter-combine", "--filter-set", "--filter-counts",
                             "--filter-compare"}) {
    reading->excludes(cmd->get_option(single));
  }
  cmd->add_flag("--reference", o->reference, "Use the reference evaluation (slow, same result)");
  LookaheadParams& l = o->lookahead;
  cmd->add_option("--base", l.base, "bound, rollout: the base policy rolled out")
      ->capture_default_str();
  cmd->add_option("--horizon", l.horizon, "bound, rollout: rollout length [steps] (0: to the end)")
      ->capture_default_str();
  cmd->add_option("--rollout-seeds", l.seeds, "bound, rollout: rollouts per candidate and map")
      ->capture_default_str();
  cmd->add_option("--samples", l.samples, "rollout: hypothesised maps per decision")
      ->capture_default_str();
  cmd->add_option("--prior", l.prior, "rollout: unknown cells from a generator's sample, or free")
      ->capture_default_str();
  cmd->add_option("--budget-ms", l.budget_ms,
                  "rollout: time budget per decision [ms] (0: none; a budget is not deterministic)")
      ->capture_default_str();
  cmd->add_option("--rollout-threads", l.threads, "bound, rollout: threads over candidates")
      ->capture_default_str();
  cmd->add_option("-r,--radius", o->radius, "Sensor radius r [cells]")->capture_default_str();
  cmd->add_option("--sensor", o->sensor, "Sensor footprint: square, circle or laser")
      ->capture_default_str();
  cmd->add_flag("--occlusion", o->occlusion, "Line-of-sight occlusion (the laser always has it)");
  cmd->add_option("--range", o->laser.range, "laser: range [cells]")->capture_default_str();
  cmd->add_option("--range-m", o->range_m,
                  "laser: range [m], divided by the map's resolution (ROS or HouseExpo maps)");
  cmd->add_option("--fov", o->laser.fov, "laser: field of view [degrees]")->capture_default_str();
  cmd->add_option("--beams", o->laser.beams, "laser: number of beams")->capture_default_str();
  cmd->add_option("--range-noise", o->laser.range_noise,
                  "laser: standard deviation of each beam's range [cells] (0: none)")
      ->capture_default_str();
  cmd->add_option("--noise-seed", o->laser.noise_seed, "laser: seed of the range noise")
      ->capture_default_str();
  cmd->add_option("--connectivity", o->connectivity, "Motion model: 4 or 8")
      ->check(CLI::IsMember({4, 8}))
      ->capture_default_str();
  cmd->add_option("--replan", o->replan, "follow (whole path) or receding (replan every step)")
      ->capture_default_str();
  cmd->add_option("--max-steps", o->max_steps, "Step cap (0: 20 W H)")->capture_default_str();
  cmd->add_option("--out", o->out, "Folder for summary.json, trajectory.csv, PNGs and the GIF");
  cmd->add_option("--snapshots", o->snapshots, "Snapshot steps: numbers, cNN (coverage %), end")
      ->capture_default_str();
  cmd->add_flag("--no-overlay", o->no_overlay, "Snapshots without frontier points and path");
  cmd->add_option("--scale", o->scale, "Pixels per cell (0: automatic)")->capture_default_str();
  cmd->add_flag("--no-gif", o->no_gif, "Do not write the animated GIF");
  cmd->add_option("--gif-every", o->gif_every, "Steps per GIF frame (0: about 200 frames)");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress line and no summary");
  cmd->callback([o, &exit_code] { run(*o, exit_code); });
}

}  // namespace scout::cli

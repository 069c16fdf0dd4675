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
#include "map_options.hpp"
#include "scout/core/error.hpp"
#include "scout/grid/map_generator_json.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/io/map_file.hpp"
#include "scout/learn/model.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "scout/run/episode_output.hpp"
#include "scout/run/run_map.hpp"
#include "scout/run/run_params.hpp"
#include "scout/viz/episode_frame.hpp"
#include "scout/world/sensor_json.hpp"
#include "world_options.hpp"

namespace scout::cli {
namespace {

using run::DecisionTrace;
using run::EpisodeOutput;
using run::PictureOptions;
using run::renderSnapshot;

// The episode's parameters are the library's RunParams (shared with Python);
// the rest is what only the command line has: where the map comes from, the
// planners to compare and the output files.
struct RunOptions {
  MapOptions map;
  std::string map_file;
  run::RunParams params;
  std::uint64_t episode_seed = 0;
  bool episode_seed_given = false;
  std::string start;
  std::vector<std::string> compare;
  io::MapReadOptions read;  ///< HouseExpo plans: the cell size
  std::string out;
  std::string snapshots = "0,c25,c50,c75,end";
  bool no_overlay = false;
  int scale = 0;
  bool no_gif = false;
  bool no_replay = false;
  int gif_every = 0;
  bool quiet = false;
};

// Records what the pictures need and prints a live progress line on a terminal.
class RunObserver final : public run::TraceObserver {
 public:
  RunObserver(std::string label, bool live) : label_(std::move(label)), live_(live) {}

  void onStep(const Belief& belief, Cell agent, std::int64_t step, std::size_t covered,
              std::size_t coverable) override {
    TraceObserver::onStep(belief, agent, step, covered, coverable);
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

 private:
  std::string label_;
  bool live_;
  std::chrono::steady_clock::time_point last_print_{};
};

void printSummary(const std::string& name, const EpisodeRecord& r) {
  std::cout << name << ": " << (r.success() ? "coverage complete" : "FAILED: " + r.failure) << '\n'
            << "  steps " << r.steps << ", travel " << r.travel() << ", decisions " << r.decisions
            << ", replans " << r.replans << ", fallbacks " << r.fallbacks << '\n'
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
    const EpisodeOutput out{truth,  run.record, run.observer->decisions, run.observer->explored,
                            sensor, nullptr,    Connectivity::Four,      run.config.name};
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
  run::RunParams params = o.params;
  if (o.episode_seed_given) params.episode_seed = o.episode_seed;
  // The world.
  run::RunMap world = run::loadRunMap(o.map_file, o.read, o.map, params.seed);
  const OccupancyGrid& truth = world.truth;
  nlohmann::ordered_json& map_json = world.description;
  const double map_resolution = world.resolution;  // [m / cell], 0 when the map has none
  const std::optional<Cell>& marked = world.marked;
  const std::optional<Cell> given = parseCellOption("--start", o.start);
  const Cell start = run::runStart(truth, given, params.seed, marked);

  const EpisodeParams ep = run::episodeParams(params, map_resolution);
  PictureOptions pictures =
      run::pictureOptions(o.snapshots, !o.no_overlay, o.scale, !o.no_gif, o.gif_every);
  pictures.replay = !o.no_replay;

  std::vector<std::string> names =
      o.compare.empty() ? std::vector<std::string>{params.planner} : o.compare;
  const run::RunModel model = run::loadRunModel(params, names);
  std::vector<PlannedRun> runs;
  for (const std::string& name : names) {
    runs.push_back({run::plannerConfig(params, name, model.model != nullptr), {}, nullptr});
  }

  const bool live = !o.quiet && isatty(STDERR_FILENO);
  bool all_succeeded = true;
  for (PlannedRun& r : runs) {
    auto planner = makePlanner(r.config, ep.sensor,
                               PlannerResources{model.model.get(), &truth, ep.done_unexplored});
    r.observer = std::make_unique<RunObserver>(r.config.name, live);
    r.record = runEpisode(truth, start, *planner, ep, r.observer.get());
    if (!o.quiet) printSummary(r.config.name, r.record);
    all_succeeded = all_succeeded && r.record.success();
  }

  if (!o.out.empty()) {
    std::vector<EpisodeOutput> outs;
    std::vector<nlohmann::ordered_json> all_parameters;
    for (const PlannedRun& r : runs) {
      const nlohmann::ordered_json planner_json =
          run::plannerJson(r.config, model.model ? model.path : "", model.d);
      const nlohmann::ordered_json parameters = run::runParametersJson(
          map_json, params, truth, start, run::startRule(given.has_value(), marked.has_value()), ep,
          planner_json);
      const std::filesystem::path dir = runs.size() == 1
                                            ? std::filesystem::path(o.out)
                                            : std::filesystem::path(o.out) / r.config.name;
      const EpisodeOutput out{truth,
                              r.record,
                              r.observer->decisions,
                              r.observer->explored,
                              ep.sensor,
                              &r.observer->explored_log,
                              ep.connectivity,
                              r.config.name};
      const auto written = run::writeEpisodeFiles(dir, out, pictures, parameters);
      if (!o.quiet)
        std::cout << "  wrote " << written.size() << " files to " << dir.string() << '\n';
      outs.push_back(out);
      all_parameters.push_back(parameters);
    }
    if (runs.size() > 1 && pictures.replay) {
      const auto path = std::filesystem::path(o.out) / "replay.html";
      run::writeCompareReplay(path, outs, all_parameters);
      if (!o.quiet) std::cout << "wrote " << path.string() << '\n';
    }
    if (runs.size() > 1) {
      const int scale = o.scale > 0 ? o.scale : run::automaticScale(truth, 300);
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
  cmd->add_option("--seed", o->params.seed,
                  "Map seed (also the start cell's and, by default, the episode's)")
      ->capture_default_str();
  cmd->add_option("--episode-seed", o->episode_seed, "Seed of the episode's frontier sampling")
      ->each([o](const std::string&) { o->episode_seed_given = true; });
  cmd->add_option("--start", o->start,
                  "Start cell X,Y (default: the map file's start marker, else drawn by the "
                  "start-cell rule)");
  cmd->add_option("--planner", o->params.planner,
                  "paper, cost-utility, max-gain, nearest, explore-lite, bound, rollout or learned")
      ->capture_default_str();
  cmd->add_option("--compare", o->compare, "Run these planners on the same map and start")
      ->expected(2, 8);
  cmd->add_option("--alpha", o->params.alpha, "Weight of H1 (newly explored cells)");
  cmd->add_option("--beta", o->params.beta, "Weight of H2 (path length)");
  cmd->add_option("--gamma", o->params.gamma,
                  "Weight of H3 (learned future return; needs a model)");
  cmd->add_option("--delta", o->params.delta, "Weight of H4 (pocket filters)");
  cmd->add_option(
         "--model", o->params.model,
         "H3 model (scout's or TorchScript); default for paper: the shipped model, gamma 1")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--no-model", o->params.no_model,
                "Do not load the shipped H3 model (paper: gamma 0)");
  cmd->add_option("--state-size", o->params.state_size,
                  "H3 state size d the model must have (0: the model card's)")
      ->capture_default_str();
  cmd->add_option("-N,--N", o->params.n, "Frontier points per decision")->capture_default_str();
  cmd->add_option("-k,--k", o->params.k, "Of which the nearest k")->capture_default_str();
  cmd->add_flag("--with-nearest", o->params.with_nearest,
                "Also evaluate the nearest frontier's own choice beside the sampled points");
  CLI::Option* reading =
      cmd->add_option("--filter-reading", o->params.filter_reading,
                      "All five H4 options at once, MASK.COMBINE.SET.COUNTS.COMPARE; the best on "
                      "development maps: temp.any.larger.explored.ge (configs/README.md)");
  cmd->add_option("--filter-mask", o->params.filter_mask,
                  "H4 reads: current, temp (temp_mask) or temp-without-point")
      ->capture_default_str();
  cmd->add_option("--filter-combine", o->params.filter_combine,
                  "H4 = any filter fires, all fire, their count, or count / filters in use: "
                  "any, all, count, fraction")
      ->capture_default_str();
  cmd->add_option("--filter-set", o->params.filter_set,
                  "H4 filters: all three, or larger (only those larger than the footprint)")
      ->capture_default_str();
  cmd->add_option("--filter-counts", o->params.filter_counts,
                  "A window cell counts when explored, or free (explored and not occupied)")
      ->capture_default_str();
  cmd->add_option("--filter-compare", o->params.filter_compare,
                  "A filter fires at sum >= xi (ge) or sum > xi (gt, the paper's words)")
      ->capture_default_str();
  for (const char* single : {"--filter-mask", "--filter-combine", "--filter-set", "--filter-counts",
                             "--filter-compare"}) {
    reading->excludes(cmd->get_option(single));
  }
  cmd->add_flag("--reference", o->params.reference,
                "Use the reference evaluation (slow, same result)");
  LookaheadParams& l = o->params.lookahead;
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
  ExploreLiteParams& el = o->params.explore_lite;
  cmd->add_option("--potential-scale", el.potential_scale,
                  "explore-lite: weight of the distance to a frontier")
      ->capture_default_str();
  cmd->add_option("--gain-scale", el.gain_scale, "explore-lite: weight of a frontier's size")
      ->capture_default_str();
  cmd->add_option("--min-frontier-size", el.min_frontier_size,
                  "explore-lite: smaller frontiers are dropped [m]")
      ->capture_default_str();
  cmd->add_option("--explore-resolution", el.resolution,
                  "explore-lite: the cell size its metres refer to [m / cell]")
      ->capture_default_str();
  addWorldOptions(*cmd, o->params);
  cmd->add_option("--range-m", o->params.range_m,
                  "laser: range [m], divided by the map's resolution (ROS or HouseExpo maps)");
  cmd->add_option("--replan", o->params.replan,
                  "follow (whole path) or receding (replan every step)")
      ->capture_default_str();
  cmd->add_option("--max-steps", o->params.max_steps, "Step cap (0: 20 W H)")
      ->capture_default_str();
  cmd->add_option("--out", o->out,
                  "Folder for summary.json, trajectory.csv, PNGs, the GIF and replay.html");
  cmd->add_option("--snapshots", o->snapshots, "Snapshot steps: numbers, cNN (coverage %), end")
      ->capture_default_str();
  cmd->add_flag("--no-overlay", o->no_overlay, "Snapshots without frontier points and path");
  cmd->add_option("--scale", o->scale, "Pixels per cell (0: automatic)")->capture_default_str();
  cmd->add_flag("--no-gif", o->no_gif, "Do not write the animated GIF");
  cmd->add_option("--gif-every", o->gif_every, "Steps per GIF frame (0: about 200 frames)");
  cmd->add_flag("--no-replay", o->no_replay,
                "Do not write replay.html (the browser replay, docs/viewer.md)");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress line and no summary");
  cmd->callback([o, &exit_code] { run(*o, exit_code); });
}

}  // namespace scout::cli

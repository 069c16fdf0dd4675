// `scout optimum`: how far from optimal. Brackets the shortest walk on the true
// map whose scans explore all of C (LB <= OPT <= UB), and on small maps solves
// it exactly; the work is scout::optimum's, this file reads options and writes
// optimum.json, the walk and its picture.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "map_options.hpp"
#include "scout/core/error.hpp"
#include "scout/grid/map_generator_json.hpp"
#include "scout/io/map_file.hpp"
#include "scout/optimum/optimum.hpp"
#include "scout/optimum/optimum_json.hpp"
#include "scout/run/episode_output.hpp"
#include "scout/run/run_map.hpp"
#include "scout/run/run_params.hpp"
#include "scout/viz/image.hpp"
#include "world_options.hpp"

namespace scout::cli {
namespace {

struct OptimumOptions {
  MapOptions map;
  std::string map_file;
  io::MapReadOptions read;
  run::RunParams world;  ///< the sensor, motion and end-rule options of `scout run`
  std::string start;
  optimum::OptimumParams params;
  bool no_lp = false;
  std::string out;
  int scale = 0;
  bool quiet = false;
};

void writeWalkFiles(const std::filesystem::path& dir, const OccupancyGrid& truth,
                    const optimum::OptimumResult& result, const SensorModel& sensor, int scale) {
  {
    std::ofstream csv(dir / "walk.csv");
    csv << "step,x,y\n";
    for (std::size_t s = 0; s < result.upper.walk.size(); ++s) {
      csv << s << ',' << result.upper.walk[s].x << ',' << result.upper.walk[s].y << '\n';
    }
    if (!csv) throw Error("cannot write " + (dir / "walk.csv").string());
  }
  if (result.upper.walk.empty()) return;
  // The walk drawn as `scout run` draws an episode's end.
  EpisodeRecord record;
  record.status = EpisodeStatus::Success;
  record.trajectory = result.upper.walk;
  record.steps = result.upper.steps;
  const std::vector<run::DecisionTrace> decisions;
  const std::vector<std::size_t> explored(record.trajectory.size(), 0);
  const run::EpisodeOutput out{truth,  record,  decisions,          explored,
                               sensor, nullptr, Connectivity::Four, "optimum"};
  const int pixels = scale > 0 ? scale : run::automaticScale(truth, 480);
  viz::writePng(dir / "walk.png", run::renderSnapshot(out, record.steps, false, pixels));
}

void runOptimum(const OptimumOptions& o, int& exit_code) {
  run::RunMap world = run::loadRunMap(o.map_file, o.read, o.map, o.world.seed);
  const OccupancyGrid& truth = world.truth;
  nlohmann::ordered_json& map_json = world.description;
  const double map_resolution = world.resolution;
  const std::optional<Cell>& marked = world.marked;
  map_json["seed"] = std::to_string(o.world.seed);
  map_json["width"] = truth.width();
  map_json["height"] = truth.height();
  const std::optional<Cell> given = parseCellOption("--start", o.start);
  const Cell start = run::runStart(truth, given, o.world.seed, marked);
  // The episode's own validation of the world options (its errors name them).
  const EpisodeParams episode = run::episodeParams(o.world, map_resolution);
  optimum::OptimumParams params = o.params;
  params.sensor = episode.sensor;
  params.connectivity = episode.connectivity;
  params.done_unexplored = episode.done_unexplored;
  params.lower.lp = !o.no_lp;
  params.validate();

  const optimum::OptimumResult result = optimum::solveOptimum(truth, start, params);
  if (!o.quiet) {
    std::cout << "optimum: " << truth.width() << " x " << truth.height() << ", start " << start
              << ", |C| = " << result.coverable << " cells, |R| = " << result.reachable << '\n';
    if (!result.feasible) {
      std::cout << "  infeasible: some cell of C is seen from no reachable cell\n";
    } else {
      const optimum::LowerBound& lb = result.lower;
      std::cout << "  LB " << lb.steps << " steps (farthest " << lb.farthest << ", area " << lb.area
                << ", region tree " << lb.region_tree << " over " << lb.witnesses
                << " witnesses, LP " << optimum::toString(lb.lp.status);
      if (lb.lp.status == optimum::LpStatus::Optimal) std::cout << " " << lb.lp.value;
      std::cout << ") in " << lb.time_s << " s\n"
                << "  UB " << result.upper.steps << " steps, travel " << result.upper.travel
                << " (greedy " << result.upper.greedy_steps << ", " << result.upper.viewpoints
                << " viewpoints) in " << result.upper.time_s << " s\n"
                << "  gap (UB - LB) / UB = " << 100.0 * result.gap() << " %\n";
      if (result.exact) {
        std::cout << "  exact: " << optimum::toString(result.exact->status);
        if (result.exact->solved()) std::cout << ", OPT " << result.exact->steps << " steps";
        std::cout << ", " << result.exact->states << " states in " << result.exact->time_s
                  << " s\n";
      }
    }
  }
  if (!o.out.empty()) {
    const std::filesystem::path dir(o.out);
    std::filesystem::create_directories(dir);
    nlohmann::ordered_json j;
    j["map"] = map_json;
    j["start"] = {start.x, start.y};
    j["params"] = optimum::optimumParamsJson(params);
    j["result"] = optimum::optimumResultJson(result);
    {
      std::ofstream file(dir / "optimum.json");
      file << j.dump(2) << '\n';
      if (!file) throw Error("cannot write " + (dir / "optimum.json").string());
    }
    writeWalkFiles(dir, truth, result, params.sensor, o.scale);
    if (!o.quiet)
      std::cout << "  wrote optimum.json, walk.csv, walk.png to " << dir.string() << '\n';
  }
  exit_code = result.feasible ? 0 : 1;
}

}  // namespace

void addOptimumCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<OptimumOptions>();
  CLI::App* cmd = app.add_subcommand(
      "optimum", "Bracket the shortest coverage walk on the true map (LB <= OPT <= UB)");
  cmd->add_option("--map", o->map_file,
                  "Map file (.png, .pgm, .map, .yaml, .json); default: generate one")
      ->check(CLI::ExistingFile);
  addReadOptions(*cmd, o->read);
  addMapOptions(*cmd, o->map);
  cmd->add_option("--seed", o->world.seed, "Map seed (also the start cell's)")
      ->capture_default_str();
  cmd->add_option("--start", o->start,
                  "Start cell X,Y (default: the map file's start marker, else drawn by the "
                  "start-cell rule)");
  addWorldOptions(*cmd, o->world);
  cmd->add_option("--range-m", o->world.range_m,
                  "laser: range [m], divided by the map's resolution (ROS or HouseExpo maps)");
  optimum::OptimumParams& p = o->params;
  cmd->add_option("--time-limit", p.upper.time_limit_s,
                  "Local search of the walk, all restarts [s]")
      ->capture_default_str();
  cmd->add_option("--rounds", p.upper.max_rounds, "Local-search rounds per restart")
      ->capture_default_str();
  cmd->add_option("--perturbations", p.upper.perturbations,
                  "Iterated local search: perturbations per restart")
      ->capture_default_str();
  cmd->add_option("--walk-seed", p.upper.seed, "Seed of the perturbations")->capture_default_str();
  cmd->add_option("--exponents", p.upper.exponents,
                  "Greedy restarts: score = new cells / steps^a, one per exponent a");
  cmd->add_flag("--no-lp", o->no_lp, "Skip the LP lower bound (GLPK)");
  cmd->add_option("--lp-time-limit", p.lower.lp_params.time_limit_s, "GLPK's time limit [s]")
      ->capture_default_str();
  cmd->add_option("--witnesses", p.lower.max_witnesses,
                  "Witness cells of the region-tree bound (0: none)")
      ->capture_default_str();
  cmd->add_flag("--exact", p.exact, "Also solve exactly (small maps, about 10 x 10)");
  cmd->add_option("--max-states", p.exact_params.max_states,
                  "Exact search: states kept before it gives up")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Write optimum.json, walk.csv and walk.png here");
  cmd->add_option("--scale", o->scale, "walk.png: pixels per cell (0: automatic)")
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", o->quiet, "Print nothing");
  cmd->callback([o, &exit_code] { runOptimum(*o, exit_code); });
}

}  // namespace scout::cli

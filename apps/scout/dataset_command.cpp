// `scout dataset`: training data (H3 states and oracle labels, or cost-to-go
// features and rollout labels) from planner runs on generated training maps
// or map files, or every row of a dataset design; resumable, with a progress
// line per map.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>
#include <tuple>
#include <vector>

#include "commands.hpp"
#include "map_options.hpp"
#include "scout/core/data_split.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/dataset_design.hpp"
#include "scout/experiment/seed_ranges.hpp"
#include "scout/learn/dataset.hpp"
#include "scout/run/run_params.hpp"
#include "world_options.hpp"

namespace scout::cli {
namespace {

struct DatasetOptions {
  MapOptions map;
  std::string map_folder;  // map files instead of a generator
  std::string split = "train";
  int count = 0;   // 0: every file of the split
  int offset = 0;  // files left out before the first
  io::MapReadOptions read;
  int maps = learn::DatasetParams{}.maps;
  int episodes = 1;
  std::uint64_t base_seed = learn::kTrainingBaseSeed;
  int d = 40;
  int horizon = 1;
  std::string objective = "gain";
  double oracle_alpha = 1;
  double oracle_beta = 12;
  int oracle_n = 15;
  int oracle_k = 12;
  int oracle_samples = 1;
  std::string planner = "paper";
  int planner_n = 0;  // 0: the planner's own N and k
  int planner_k = 0;
  int every = learn::DatasetParams{}.every;
  int jobs = 0;
  run::RunParams world;  // sensor, connectivity and end rule, as `scout run` has them
  bool planner_with_nearest = false;
  std::string out;
  bool quiet = false;
  std::string label = "future-return";
  std::string rollout_base = "cost-utility";
  int rollout_horizon = 0;
  int rollout_seeds = 1;
  std::string planner_model;
  std::string shard = "1/1";
  std::string design;
  bool quick = false;
};

// Every development and evaluation base seed is refused
// (configs/seed_ranges.toml, experiment/seed_ranges.hpp).
void refuseEvaluationSeeds(std::uint64_t base, const std::string& name = "--base-seed") {
  experiment::refuseUntrainableSeed(base, experiment::shippedSeedRanges(), name);
}

int jobsOf(const DatasetOptions& o) {
  return o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
}

// The map files of --map-folder: the split's files by name, --count of them
// after the first --offset.
std::vector<std::filesystem::path> folderFiles(const DatasetOptions& o) {
  const FileSplit split = parseFileSplit(o.split, "--split");
  if (split == FileSplit::Evaluation) {
    throw ParameterError("--split", o.split,
                         "train, dev or all: evaluation files are never labelled "
                         "(configs/README.md, seed ranges)");
  }
  requireInRange("--count", o.count, 0, 1000000);
  requireInRange("--offset", o.offset, 0, 1000000);
  std::vector<std::filesystem::path> files =
      io::listMapFiles(o.map_folder, split, o.count, o.offset);
  if (files.empty()) {
    throw ParameterError("--map-folder", o.map_folder,
                         std::string("a folder with map files (") + io::readableMapExtensions() +
                             ") of split " + o.split);
  }
  for (const std::filesystem::path& f : files) {
    if (fileSplitOf(f.filename().string()) == FileSplit::Evaluation) {
      throw ParameterError("--split", o.split,
                           "train or dev: the folder's evaluation files (" + f.filename().string() +
                               ") are never labelled");
    }
  }
  return files;
}

// One progress line per finished map; `row` names the design's row ("" for none).
class ProgressLines {
 public:
  explicit ProgressLines(bool quiet) : quiet_(quiet) {}
  void operator()(const std::string& row, const learn::DatasetMapReport& r, std::size_t done,
                  std::size_t total) {
    samples_ += r.samples;
    ++fresh_maps_;
    if (quiet_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    std::cerr << "dataset: " << (row.empty() ? "" : row + ": ") << "map " << done << "/" << total
              << " (j " << r.map << ", seed " << r.map_seed << "): " << r.samples
              << " samples from " << r.recorded << " of " << r.decisions << " decisions in "
              << r.seconds << " s; " << samples_ << " new samples, " << static_cast<int>(elapsed)
              << " s elapsed";
    if (row.empty()) {
      const double eta =
          elapsed / static_cast<double>(fresh_maps_) * static_cast<double>(total - done);
      std::cerr << ", ETA " << static_cast<int>(eta) << " s";
    }
    std::cerr << '\n';
  }

 private:
  bool quiet_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  std::size_t samples_ = 0;
  std::size_t fresh_maps_ = 0;
};

void runDesign(const DatasetOptions& o, const CLI::App& cmd) {
  // The design sets every dataset parameter; an option beside it would be ignored.
  for (const CLI::Option* opt : cmd.get_options()) {
    const std::string name = opt->get_name();
    if (opt->count() == 0 || name == "--design" || name == "--out" || name == "--shard" ||
        name == "--quick" || name == "--jobs" || name == "--quiet") {
      continue;
    }
    throw ParameterError(name, "given with --design",
                         "none: the design sets every dataset parameter (only --out, --shard, "
                         "--quick, --jobs and --quiet go with it)");
  }
  experiment::DatasetDesign design = experiment::loadDatasetDesign(
      o.design, [](std::uint64_t seed) { refuseEvaluationSeeds(seed, "base_seed"); });
  if (o.quick) design = experiment::quickDesign(std::move(design));
  const auto [shard_index, shard_count] = parseShard(o.shard);
  ProgressLines lines(o.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<experiment::DesignRowSummary> rows = experiment::generateDesign(
      design, o.out, jobsOf(o), shard_index, shard_count,
      [&lines](const std::string& row, const learn::DatasetMapReport& r, std::size_t done,
               std::size_t total) { lines(row, r, done, total); });
  if (o.quiet) return;
  std::size_t samples = 0;
  for (const experiment::DesignRowSummary& row : rows) {
    const learn::DatasetSummary& s = row.summary;
    samples += s.samples;
    std::cout << "dataset: " << row.name << ": " << s.samples << " samples"
              << (s.already_complete
                      ? " (already complete)"
                      : " (" + std::to_string(s.maps_generated) + " maps generated, " +
                            std::to_string(s.maps_resumed) + " resumed)")
              << '\n';
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "dataset: design " << o.design << ": " << rows.size() << " rows, " << samples
            << " samples in " << seconds << " s into " << o.out
            << (shard_count > 1 ? "; shard " + o.shard +
                                      " done: run again without --shard into the same folder to "
                                      "finish every row"
                                : "")
            << '\n';
}

void run(const DatasetOptions& o, const CLI::App& cmd) {
  if (!o.design.empty()) {
    runDesign(o, cmd);
    return;
  }
  if (o.quick) throw ParameterError("--quick", "without --design", "a --design to cut short");
  refuseEvaluationSeeds(o.base_seed);
  learn::DatasetParams p;
  if (o.map_folder.empty()) {
    if (o.count != 0 || o.offset != 0) {
      throw ParameterError(o.count != 0 ? "--count" : "--offset",
                           std::to_string(o.count != 0 ? o.count : o.offset),
                           "0 (it applies to --map-folder only)");
    }
    p.generator = toGeneratorParams(o.map);
    p.maps = o.maps;
  } else {
    p.files = folderFiles(o);
    p.read = o.read;
    p.maps = static_cast<int>(p.files.size());
  }
  p.episodes = o.episodes;
  p.base_seed = o.base_seed;
  p.d = o.d;
  p.oracle.horizon = o.horizon;
  p.oracle.objective = learn::parseOracleObjective(o.objective);
  p.oracle.alpha = o.oracle_alpha;
  p.oracle.beta = o.oracle_beta;
  p.oracle.sampling = {o.oracle_n, o.oracle_k};
  p.oracle.samples = o.oracle_samples;
  const EpisodeParams world = run::episodeParams(o.world);
  p.oracle.sensor = world.sensor;
  p.oracle.connectivity = world.connectivity;
  p.done_unexplored = world.done_unexplored;
  p.planner = defaultPlannerConfig(o.planner);
  requireInRange("--planner-N", o.planner_n, 0, 4096);
  requireInRange("--planner-k", o.planner_k, 0, 4096);
  if (o.planner_n > 0) p.planner.frontier.sampling.n = o.planner_n;
  if (o.planner_k > 0) p.planner.frontier.sampling.k = o.planner_k;
  if (o.planner_with_nearest) {
    if (!p.planner.usesFrontierParams()) {
      throw ParameterError("--planner-with-nearest", o.planner,
                           "a frontier planner (paper, cost-utility, max-gain, bound, learned)");
    }
    p.planner.frontier.sampling.with_nearest = true;
  }
  p.label = learn::parseDatasetLabel(o.label);
  p.rollout_base = defaultPlannerConfig(o.rollout_base);
  p.rollout_horizon = o.rollout_horizon;
  p.rollout_seeds = o.rollout_seeds;
  p.planner_model = o.planner_model;
  std::tie(p.shard_index, p.shard_count) = parseShard(o.shard);
  p.every = o.every;
  p.jobs = jobsOf(o);
  ProgressLines lines(o.quiet);
  const auto progress = [&lines](const learn::DatasetMapReport& r, std::size_t done,
                                 std::size_t total) { lines("", r, done, total); };
  const learn::DatasetSummary s = learn::generateDataset(p, o.out, progress);
  if (o.quiet) return;
  if (s.already_complete) {
    std::cout << "dataset: " << o.out << " is already complete (" << s.samples << " samples)\n";
    return;
  }
  if (p.shard_count > 1) {
    std::cout << "dataset: shard " << o.shard << " done, " << s.samples << " samples ("
              << s.maps_generated << " maps generated, " << s.maps_resumed
              << " resumed); finish with scout dataset-merge\n";
    return;
  }
  std::cout << "dataset: " << s.samples << " samples from " << p.maps << " maps ("
            << s.maps_generated << " generated, " << s.maps_resumed << " resumed) in " << s.seconds
            << " s; card " << o.out << "/card.json\n";
}

}  // namespace

void addDatasetCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<DatasetOptions>();
  CLI::App* cmd = app.add_subcommand(
      "dataset",
      "Record training data: candidate states and clairvoyant oracle labels (H3), or features "
      "and rollout labels (cost-to-go)");
  addMapOptions(*cmd, o->map);
  CLI::Option* maps = cmd->add_option("--maps", o->maps, "Training maps")->capture_default_str();
  CLI::Option* folder =
      cmd->add_option("--map-folder", o->map_folder,
                      "Map files instead of generated maps: the folder's files of --split, "
                      "sorted by name (map j: seed deriveSeed(base seed, j), the file's start "
                      "marker, else the start-cell rule)")
          ->check(CLI::ExistingDirectory);
  cmd->add_option("--split", o->split,
                  "--map-folder: train, dev or all (core/data_split.hpp; evaluation files are "
                  "refused)")
      ->capture_default_str();
  cmd->add_option("--count", o->count, "--map-folder: the first N files of the split (0: all)")
      ->capture_default_str();
  cmd->add_option("--offset", o->offset, "--map-folder: leave out the first N files of the split")
      ->capture_default_str();
  addReadOptions(*cmd, o->read);
  folder->excludes(maps);
  for (const char* generated : {"--generator", "--size", "--width", "--height"}) {
    folder->excludes(cmd->get_option(generated));
  }
  cmd->add_option("--episodes", o->episodes, "Episodes per map")->capture_default_str();
  cmd->add_option("--base-seed", o->base_seed,
                  "Base seed of the training maps (never an evaluation seed)")
      ->capture_default_str();
  cmd->add_option("--d", o->d, "State size d [cells]")->capture_default_str();
  cmd->add_option("--T", o->horizon, "Oracle look-ahead T [decisions]")->capture_default_str();
  cmd->add_option("--objective", o->objective,
                  "Oracle reward: gain (H1) or full (alpha H1 - beta H2)")
      ->capture_default_str();
  cmd->add_option("--oracle-alpha", o->oracle_alpha, "alpha of the full objective")
      ->capture_default_str();
  cmd->add_option("--oracle-beta", o->oracle_beta, "beta of the full objective")
      ->capture_default_str();
  cmd->add_option("--oracle-N", o->oracle_n, "Frontier points per oracle node")
      ->capture_default_str();
  cmd->add_option("--oracle-k", o->oracle_k, "Of which the nearest k")->capture_default_str();
  cmd->add_option("--oracle-samples", o->oracle_samples,
                  "Sampling draws averaged per label (1: SPEC; more: less label noise)")
      ->capture_default_str();
  cmd->add_option("--planner", o->planner, "Planner whose decisions are recorded (gamma = 0)")
      ->capture_default_str();
  cmd->add_option("--planner-N", o->planner_n,
                  "Frontier points per decision of the recording planner (0: its default)")
      ->capture_default_str();
  cmd->add_option("--planner-k", o->planner_k, "Of which the nearest k (0: its default)")
      ->capture_default_str();
  cmd->add_flag("--planner-with-nearest", o->planner_with_nearest,
                "The recording planner also evaluates the nearest frontier's own choice");
  cmd->add_option("--every", o->every, "Record every n-th decision")->capture_default_str();
  cmd->add_option("-j,--jobs", o->jobs, "Maps in parallel (0: one per core)")
      ->capture_default_str();
  addWorldOptions(*cmd, o->world);
  cmd->add_option("--out", o->out,
                  "Dataset folder (resumed if it holds an unfinished one); with --design the "
                  "folder of the rows' datasets")
      ->required();
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines");
  cmd->add_option("--label", o->label,
                  "future-return (the paper's H3 oracle) or cost-to-go (rollout cost on the truth)")
      ->capture_default_str();
  cmd->add_option("--rollout-base", o->rollout_base,
                  "cost-to-go: the rolled-out base policy (a classic planner: nearest, "
                  "explore-lite, cost-utility, ...)")
      ->capture_default_str();
  cmd->add_option("--rollout-horizon", o->rollout_horizon,
                  "cost-to-go: rollout length [steps] (0: to full coverage)")
      ->capture_default_str();
  cmd->add_option("--rollout-seeds", o->rollout_seeds, "cost-to-go: rollouts per candidate")
      ->capture_default_str();
  cmd->add_option("--planner-model", o->planner_model,
                  "cost-to-go model of a learned collecting planner (DAgger)");
  cmd->add_option("--shard", o->shard, "Generate only slice I of K of the maps (I/K)")
      ->capture_default_str();
  cmd->add_option("--design", o->design,
                  "A dataset design (configs/generalize_train.toml): one cost-to-go dataset per "
                  "row into --out/ROW")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--quick", o->quick, "--design: one map per row (a smoke test)");
  cmd->callback([o, cmd, &exit_code] {
    run(*o, *cmd);
    exit_code = 0;
  });

  auto merge = std::make_shared<std::pair<std::string, std::vector<std::string>>>();
  CLI::App* m = app.add_subcommand("dataset-merge",
                                   "Merge the shard folders of one dataset into a finished one");
  m->add_option("--out", merge->first, "The finished dataset's folder")->required();
  m->add_option("shards", merge->second, "The shard folders (scout dataset --shard I/K)")
      ->required();
  m->callback([merge, &exit_code] {
    std::vector<std::filesystem::path> dirs(merge->second.begin(), merge->second.end());
    const learn::DatasetSummary s = learn::mergeDatasetShards(dirs, merge->first);
    std::cout << "dataset-merge: " << s.samples << " samples from " << s.maps_resumed
              << " maps; card " << merge->first << "/card.json\n";
    exit_code = 0;
  });
}

}  // namespace scout::cli

// `scout dataset`: H3 training data (states and oracle labels) from planner
// runs on generated training maps; resumable, with a progress line per map.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>
#include <tuple>

#include "commands.hpp"
#include "map_options.hpp"
#include "scout/core/error.hpp"
#include "scout/learn/dataset.hpp"
#include "scout/paper/beyond.hpp"
#include "scout/paper/published.hpp"

namespace scout::cli {
namespace {

struct DatasetOptions {
  MapOptions map;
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
  int radius = 3;
  std::string out;
  bool quiet = false;
  std::string label = "future-return";
  std::string rollout_base = "cost-utility";
  int rollout_horizon = 0;
  int rollout_seeds = 1;
  std::string planner_model;
  std::string shard = "1/1";
};

void refuseEvaluationSeeds(std::uint64_t base) {
  using namespace scout::paper;
  const auto in = [base](std::uint64_t first, int count) {
    return base >= first && base < first + static_cast<std::uint64_t>(count);
  };
  if (base == kParamsEvaluationSeed || base == kMapSizesEvaluationSeed ||
      base == kBeyondConfirmationSeed || in(kCalibrationSeed, 100) ||
      in(kBeyondEvaluationSeed, kBeyondFamilies) ||
      in(kBeyondRetiredEvaluationSeed, kBeyondFamilies) ||
      in(kBeyondDevelopmentSeed, kBeyondFamilies)) {
    throw ParameterError(
        "--base-seed", std::to_string(base),
        "a seed no evaluation or development config uses (" +
            std::to_string(kParamsEvaluationSeed) + ", " + std::to_string(kMapSizesEvaluationSeed) +
            ", " + std::to_string(kCalibrationSeed) + " .. " +
            std::to_string(kCalibrationSeed + 99) + ", " + std::to_string(kBeyondEvaluationSeed) +
            " .. " + std::to_string(kBeyondEvaluationSeed + kBeyondFamilies - 1) + ", " +
            std::to_string(kBeyondConfirmationSeed) + ", " +
            std::to_string(kBeyondRetiredEvaluationSeed) + " .. " +
            std::to_string(kBeyondRetiredEvaluationSeed + kBeyondFamilies - 1) + " and " +
            std::to_string(kBeyondDevelopmentSeed) + " .. " +
            std::to_string(kBeyondDevelopmentSeed + kBeyondFamilies - 1) + " are taken)");
  }
}

void run(const DatasetOptions& o) {
  refuseEvaluationSeeds(o.base_seed);
  learn::DatasetParams p;
  p.generator = toGeneratorParams(o.map);
  p.maps = o.maps;
  p.episodes = o.episodes;
  p.base_seed = o.base_seed;
  p.d = o.d;
  p.oracle.horizon = o.horizon;
  p.oracle.objective = learn::parseOracleObjective(o.objective);
  p.oracle.alpha = o.oracle_alpha;
  p.oracle.beta = o.oracle_beta;
  p.oracle.sampling = {o.oracle_n, o.oracle_k};
  p.oracle.samples = o.oracle_samples;
  p.oracle.sensor.radius = o.radius;
  p.planner = defaultPlannerConfig(o.planner);
  requireInRange("--planner-N", o.planner_n, 0, 4096);
  requireInRange("--planner-k", o.planner_k, 0, 4096);
  if (o.planner_n > 0) p.planner.frontier.sampling.n = o.planner_n;
  if (o.planner_k > 0) p.planner.frontier.sampling.k = o.planner_k;
  p.label = learn::parseDatasetLabel(o.label);
  p.rollout_base = defaultPlannerConfig(o.rollout_base);
  p.rollout_horizon = o.rollout_horizon;
  p.rollout_seeds = o.rollout_seeds;
  p.planner_model = o.planner_model;
  std::tie(p.shard_index, p.shard_count) = parseShard(o.shard);
  p.every = o.every;
  p.jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t samples = 0;
  std::size_t fresh_maps = 0;
  const auto progress = [&](const learn::DatasetMapReport& r, std::size_t done, std::size_t total) {
    samples += r.samples;
    ++fresh_maps;
    if (o.quiet) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double eta =
        elapsed / static_cast<double>(fresh_maps) * static_cast<double>(total - done);
    std::cerr << "dataset: map " << done << "/" << total << " (j " << r.map << ", seed "
              << r.map_seed << "): " << r.samples << " samples from " << r.recorded << " of "
              << r.decisions << " decisions in " << r.seconds << " s; " << samples
              << " new samples, " << static_cast<int>(elapsed) << " s elapsed, ETA "
              << static_cast<int>(eta) << " s\n";
  };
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
  std::cout << "dataset: " << s.samples << " samples from " << o.maps << " maps ("
            << s.maps_generated << " generated, " << s.maps_resumed << " resumed) in " << s.seconds
            << " s; card " << o.out << "/card.json\n";
}

}  // namespace

void addDatasetCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<DatasetOptions>();
  CLI::App* cmd = app.add_subcommand(
      "dataset", "Record H3 training data: candidate states and clairvoyant oracle labels");
  addMapOptions(*cmd, o->map);
  cmd->add_option("--maps", o->maps, "Training maps")->capture_default_str();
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
  cmd->add_option("--every", o->every, "Record every n-th decision")->capture_default_str();
  cmd->add_option("-j,--jobs", o->jobs, "Maps in parallel (0: one per core)")
      ->capture_default_str();
  cmd->add_option("-r,--radius", o->radius, "Sensor radius r [cells]")->capture_default_str();
  cmd->add_option("--out", o->out, "Dataset folder (resumed if it holds an unfinished one)")
      ->required();
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines");
  cmd->add_option("--label", o->label,
                  "future-return (the paper's H3 oracle) or cost-to-go (rollout cost on the truth)")
      ->capture_default_str();
  cmd->add_option("--rollout-base", o->rollout_base, "cost-to-go: the rolled-out base policy")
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
  cmd->callback([o, &exit_code] {
    run(*o);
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

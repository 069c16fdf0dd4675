#pragma once
/// Beyond the paper (configs/beyond.toml): the clairvoyant rollout bound, the
/// deployable rollout planner, the learned planner and the paper's planner
/// against cost-utility 1:15, and the learned planner against the strongest
/// classic planner of each family (the nearest frontier, chosen on
/// development maps), on random rectangles, rooms and mazes at L = 50 .. 150.
///
/// The config names its map sets FAMILY (the full design) and FAMILY-la-L
/// (the first maps of FAMILY at side L, one episode each, where the look-ahead
/// planners run). The table reads the rows it needs by those names and by the
/// planner labels of the config (kBeyondPlanners).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "scout/experiment/config.hpp"
#include "scout/experiment/report.hpp"

namespace scout::paper {

/// Seed ranges of the learned planner (configs/README.md, "Seed ranges"):
/// training maps 92000001 + r and 92000101 + r (rectangles and rooms, DAgger
/// round r), development maps 62000001 .. 62000003 (rectangles, rooms, maze),
/// evaluation maps 20241211 .. 20241213, and 20241222 (the rooms maps of the
/// confirmatory run, configs/beyond_rooms_confirmation.toml). The first
/// evaluation maps, 20241201 .. 20241203, were looked at by two evaluations
/// and are retired: no choice is made on them and no dataset is drawn from
/// them either.
inline constexpr std::uint64_t kBeyondTrainingSeed = 92000001;
inline constexpr std::uint64_t kBeyondDevelopmentSeed = 62000001;
inline constexpr std::uint64_t kBeyondEvaluationSeed = 20241211;
inline constexpr std::uint64_t kBeyondConfirmationSeed = 20241222;
inline constexpr std::uint64_t kBeyondRetiredEvaluationSeed = 20241201;
inline constexpr int kBeyondFamilies = 3;

/// configs/beyond.toml of the source tree.
std::filesystem::path defaultBeyondConfig();

/// How much of configs/beyond.toml to run.
struct BeyondDesign {
  bool quick = false;       ///< one map per set and size, one episode, short rollouts
  bool bound_only = false;  ///< only cu-1:15 and the bound on the random-map *-la-* sets
  void validate() const {}
};

/// The experiment of configs/beyond.toml under a design. --quick keeps every
/// family and size but 1 map, 1 episode and rollouts cut at 30 steps.
experiment::ExperimentConfig beyondConfig(const std::filesystem::path& toml,
                                          const BeyondDesign& design);

/// One Markdown table per family: per side L, mu of cost-utility 1:15, then S
/// [%] with its 95 % interval, Wilcoxon p and maps for the bound, the rollout
/// planner, the learned planner and the paper's planner (against 1:15), the
/// paper's published S, and the learned planner against the nearest frontier.
/// "-" where a planner did not run. `against_nearest` is the same results
/// reported with the nearest frontier as every planner's baseline
/// (ReportOptions::baseline). Throws Error when a full-design row is missing.
std::string beyondTables(const experiment::Report& report,
                         const experiment::Report& against_nearest,
                         const experiment::ExperimentConfig& config);

/// Plot options that add beyond_s_vs_size.png (a panel per family, the
/// paper's published S on the random maps) to writeReport's plots.
experiment::PlotOptions beyondPlotOptions();

/// Only the bound's rows of the random maps (`scout reproduce bound`).
std::string boundTable(const experiment::Report& report,
                       const experiment::ExperimentConfig& config);

/// configs/beyond_rooms_confirmation.toml of the source tree: the
/// confirmatory run of the learned planner against the nearest frontier on
/// rooms maps of 150 x 150 (`scout reproduce rooms-confirmation`).
std::filesystem::path defaultRoomsConfirmationConfig();

/// Its experiment; `quick` keeps 1 map of each set (BeyondDesign::quick).
experiment::ExperimentConfig roomsConfirmationConfig(const std::filesystem::path& toml,
                                                     const BeyondDesign& design);

/// Per map set and side: a row per planner of the config with maps, mu, S
/// [%] against cost-utility 1:15 and against the nearest frontier (95 %
/// interval paired over maps, Wilcoxon p). Throws Error when a row is missing.
std::string roomsConfirmationTable(const experiment::Report& report,
                                   const experiment::Report& against_nearest,
                                   const experiment::ExperimentConfig& config);

}  // namespace scout::paper

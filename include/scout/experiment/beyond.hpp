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

#include <filesystem>
#include <string>
#include <vector>

#include "scout/experiment/config.hpp"
#include "scout/experiment/report.hpp"

namespace scout::experiment {

/// Published S [%] of the paper's full planner (H3 + H4, 1:12:1:20) against
/// cost-utility 1:15 on its random maps (SPEC.md, map sizes).
double paperPublishedS(int side);

/// configs/beyond.toml of the source tree.
std::filesystem::path defaultBeyondConfig();

/// How much of configs/beyond.toml to run.
struct BeyondDesign {
  bool quick = false;     ///< one map per set and size, one episode, short rollouts
  bool bound_only = false;  ///< only cu-1:15 and the bound on the random-map *-la-* sets
  void validate() const {}
};

/// The experiment of configs/beyond.toml under a design. --quick keeps every
/// family and size but 1 map, 1 episode and rollouts cut at 30 steps.
ExperimentConfig beyondConfig(const std::filesystem::path& toml, const BeyondDesign& design);

/// One Markdown table per family: per side L, mu of cost-utility 1:15, then S
/// [%] with its 95 % interval, Wilcoxon p and maps for the bound, the rollout
/// planner, the learned planner and the paper's planner (against 1:15), the
/// paper's published S, and the learned planner against the nearest frontier.
/// "-" where a planner did not run. Throws Error when a full-design row is
/// missing.
std::string beyondTables(const Report& report, const ExperimentConfig& config);

/// Only the bound's rows of the random maps (`scout reproduce bound`).
std::string boundTable(const Report& report, const ExperimentConfig& config);

}  // namespace scout::experiment

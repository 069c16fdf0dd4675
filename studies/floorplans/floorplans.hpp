#pragma once
/// Evaluation on real floor plans (configs/floorplans.toml): the five HouseExpo
/// plans shipped in ../shared/data/houseexpo/ at 0.1 m per cell, a 360 degree
/// laser of range 4 m (40 cells), the classic planners and the learned one
/// against cost-utility 1:15. Evaluation only: nothing is tuned on these plans.

#include <filesystem>
#include <string>

#include "scout/experiment/config.hpp"
#include "scout/experiment/report.hpp"

namespace scout::experiment {

/// configs/floorplans.toml of the source tree.
std::filesystem::path defaultFloorplansConfig();

/// How much of the experiment to run.
struct FloorplansDesign {
  bool quick = false;  ///< the first 3 plans, 1 episode each (tests)
  void validate() const {}
};

/// The experiment of `toml` under a design; its models (the learned planner's
/// cost-to-go model) are checked by `models`.
ExperimentConfig floorplansConfig(const std::filesystem::path& toml, const FloorplansDesign& design,
                                  const ModelFiles& models);

/// One Markdown table, a row per planner of the config on every map set of
/// file maps: mu [steps] with its 95 % interval over plans, S [%] against the
/// planner's baseline with its paired 95 % interval and Wilcoxon p, plans
/// compared, failed episodes, decisions and wall time per episode. Throws Error
/// when a planner has no row.
std::string floorplansTable(const Report& report, const ExperimentConfig& config);

}  // namespace scout::experiment

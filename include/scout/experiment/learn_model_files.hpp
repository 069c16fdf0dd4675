#pragma once
/// The model files of scout::learn for the experiment library (target
/// scout::experiment_learn): H3 models (scout's weights or TorchScript, with
/// libtorch where the build has it) for the paper planners, cost-to-go models
/// for the learned planner.

#include <memory>

#include "scout/experiment/config.hpp"
#include "scout/experiment/model_files.hpp"

namespace scout::experiment {

/// Checks and loads with scout::learn (see ModelFiles).
const ModelFiles& learnModelFiles();

/// learnModelFiles().check(planner): no-op without a model.
void checkModel(PlannerSpec& planner);
/// learnModelFiles().load(planner).
std::unique_ptr<FutureReturnModel> loadPlannerModel(const PlannerSpec& planner);

}  // namespace scout::experiment

#include "scout/experiment/learn_model_files.hpp"

#include "scout/core/error.hpp"
#include "scout/learn/cost_to_go_model.hpp"
#include "scout/learn/model.hpp"

namespace scout::experiment {

namespace {

class LearnModelFiles final : public ModelFiles {
 public:
  void check(PlannerSpec& planner) const override {
    if (planner.model.path.empty()) return;
    const bool cost_to_go = learn::isCostToGoModelFile(planner.model.path);
    if (cost_to_go != (planner.config.traits().model == PlannerModel::CostToGo)) {
      throw Error("planner " + planner.label + ": the model " + planner.model.path.string() +
                  (cost_to_go ? " is a cost-to-go model, which only the learned planner takes"
                              : " is an H3 model; the learned planner takes a cost-to-go model"));
    }
    if (cost_to_go) {
      learn::CostToGoModel::load(planner.model.path);  // throws for a malformed file
    } else {
      const std::unique_ptr<learn::LearnedModel> model = learn::loadModel(planner.model.path);
      if (planner.model.d != 0 && planner.model.d != model->d()) {
        throw Error("planner " + planner.label + ": the model " + planner.model.path.string() +
                    " has d = " + std::to_string(model->d()) +
                    ", the planner asks for d = " + std::to_string(planner.model.d));
      }
      planner.model.d = model->d();
    }
    planner.model.hash = modelFileHash(planner.model.path);
  }

  [[nodiscard]] std::unique_ptr<FutureReturnModel> load(const PlannerSpec& planner) const override {
    if (planner.model.path.empty()) return nullptr;
    if (planner.config.traits().model == PlannerModel::CostToGo) {
      return learn::CostToGoModel::load(planner.model.path);
    }
    return learn::loadModel(planner.model.path, {planner.model.d, 1});
  }
};

}  // namespace

const ModelFiles& learnModelFiles() {
  static const LearnModelFiles files;
  return files;
}

void checkModel(PlannerSpec& planner) { learnModelFiles().check(planner); }

std::unique_ptr<FutureReturnModel> loadPlannerModel(const PlannerSpec& planner) {
  return learnModelFiles().load(planner);
}

}  // namespace scout::experiment

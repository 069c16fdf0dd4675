#include "studies/paper/designs.hpp"

#include "scout/core/data_dir.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/learn_model_files.hpp"

namespace scout::paper {

using experiment::ExperimentConfig;
using experiment::MapSetSpec;
using experiment::PlannerSpec;

namespace {

// The models of the overrides in the place of those the file names; a
// planner without an override keeps the default lookup, so the file still
// says which planners have a model at all.
class OverriddenModels final : public experiment::ModelFiles {
 public:
  explicit OverriddenModels(const DesignOverrides& overrides) : overrides_(overrides) {}
  [[nodiscard]] std::filesystem::path resolve(
      const std::string& planner, const std::string& text,
      const std::filesystem::path& base_dir) const override {
    if (const auto it = overrides_.planner_models.find(planner);
        it != overrides_.planner_models.end()) {
      return existing(it->second);
    }
    if (!overrides_.model.empty()) return existing(overrides_.model);
    return ModelFiles::resolve(planner, text, base_dir);
  }
  void check(PlannerSpec& planner) const override { experiment::learnModelFiles().check(planner); }
  [[nodiscard]] std::unique_ptr<FutureReturnModel> load(const PlannerSpec& planner) const override {
    return experiment::learnModelFiles().load(planner);
  }

 private:
  static std::filesystem::path existing(const std::filesystem::path& path) {
    if (!std::filesystem::is_regular_file(path)) {
      throw Error("no such model file (looked for " + path.string() + ")");
    }
    return path.lexically_normal();
  }
  const DesignOverrides& overrides_;
};

}  // namespace

std::string designFileName(PaperDesign design) {
  switch (design) {
    case PaperDesign::Params:
      return "configs/paper_params.toml";
    case PaperDesign::GammaOne:
      return "configs/paper_gamma1.toml";
    case PaperDesign::StateSize:
      return "configs/paper_state_size.toml";
    case PaperDesign::Horizon:
      return "configs/paper_horizon.toml";
    case PaperDesign::Delta:
      return "configs/paper_delta.toml";
    case PaperDesign::MapSizes:
      return "configs/paper_map_sizes.toml";
  }
  throw Error("unknown paper design");
}

std::filesystem::path designFile(PaperDesign design) {
  const std::string name = designFileName(design);
  return shippedFile(name).value_or(name);
}

void DesignOverrides::validate() const {
  requireInRange("maps", maps, 0, 100000);
  requireInRange("episodes", episodes, 0, 100000);
}

bool DesignOverrides::any() const noexcept {
  return maps > 0 || episodes > 0 || base_seed || start || !model.empty() ||
         !planner_models.empty();
}

ExperimentConfig loadDesign(const std::filesystem::path& toml, const DesignOverrides& overrides) {
  overrides.validate();
  ExperimentConfig config = experiment::loadExperimentConfig(toml, OverriddenModels(overrides));
  if (!overrides.any()) return config;
  for (MapSetSpec& set : config.map_sets) {
    if (overrides.maps > 0) set.count = overrides.maps;
    if (overrides.base_seed) set.base_seed = *overrides.base_seed;
  }
  if (overrides.episodes > 0) config.episodes = overrides.episodes;
  if (overrides.start) config.world.start = *overrides.start;
  config.validate();
  config.source_text = experiment::configToToml(config);
  return config;
}

ExperimentConfig loadDesign(PaperDesign design, const DesignOverrides& overrides) {
  return loadDesign(designFile(design), overrides);
}

}  // namespace scout::paper

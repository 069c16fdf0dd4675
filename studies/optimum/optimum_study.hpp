#pragma once
/// How far from optimal, the study (issue 24, `scout reproduce optimum`,
/// configs/optimum.toml): every planner's steps / UB and steps / LB against the
/// offline optimum on random maps at L = 30 / 50 / 75 / 100 and on rooms, from
/// the optimum cache of the experiment (experiment/optimum_cache.hpp).

#include <filesystem>
#include <string>

#include "scout/experiment/config.hpp"
#include "scout/experiment/report.hpp"

namespace scout::experiment {

/// configs/optimum.toml of the source tree.
std::filesystem::path defaultOptimumConfig();

/// How much of the study to run.
struct OptimumDesign {
  /// Seconds, for tests: per map generator the map set of the smallest maps,
  /// played at 20 x 20, 2 maps, 1 episode; optimum_time_limit 10 s and 20
  /// perturbations; planners left without a map set are dropped.
  bool quick = false;
  void validate() const {}
};

/// The experiment of `toml` under a design (it must have optimum = true); its
/// models are checked by `models`. Throws ParseError / ParameterError.
ExperimentConfig optimumStudyConfig(const std::filesystem::path& toml, const OptimumDesign& design,
                                    const ModelFiles& models);

/// Markdown: a row per planner, a column per map set (in config order), each
/// cell "steps / UB [95 % CI]" ("-" where the planner does not run); then the
/// same for steps / LB, and a row of the bracket per map set (mean LB, UB and
/// gap). Throws Error when the report holds no optima.
std::string optimumTable(const Report& report, const ExperimentConfig& config);

/// The figure's data: map_set,generator,width,height,planner,maps,steps_over_ub,
/// steps_over_ub_lo,steps_over_ub_hi,steps_over_lb,steps_over_lb_lo,
/// steps_over_lb_hi,lb,ub,gap (scripts/plot_optimum.py).
std::string optimumCsv(const Report& report, const ExperimentConfig& config);

}  // namespace scout::experiment

#pragma once
/// Planners by name, so the CLI and experiment configs can pick one.
///
/// | name         | what it is                                     | defaults                     |
/// |--------------|------------------------------------------------|------------------------------|
/// | paper        | the paper's planner: H1, H2, H3, H4            | 1 : 12 : 0 : 20 (gamma = 1
/// with a model) | | cost-utility | Simmons / Moorehead: alpha*H1 - beta*H2         | 1 : 15 (the
/// paper's baseline) | | max-gain     | maximum information gain: H1 only               | 1 : 0 |
/// | nearest      | Yamauchi 1997: nearest frontier by path length  | - |

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scout/planner/frontier_planner.hpp"
#include "scout/planner/planner.hpp"

namespace scout {

struct PlannerConfig {
  std::string name = "paper";
  FrontierPlannerParams frontier;  ///< ignored by "nearest"
  void validate() const;
};

std::vector<std::string> plannerNames();
/// Defaults of a named planner; throws ParameterError for an unknown name.
PlannerConfig defaultPlannerConfig(const std::string& name);
/// Builds the planner. `h3` may be null when gamma is 0; it must outlive the planner.
std::unique_ptr<Planner> makePlanner(const PlannerConfig& config, const SensorModel& sensor,
                                     FutureReturnModel* h3 = nullptr);

}  // namespace scout

#pragma once
// clang-format off
/// Planners by name, so the CLI and experiment configs can pick one. The one
/// table of them is kPlanners in planner_registry.cpp:
///
/// | name         | what it is                                         | alpha : beta : gamma : delta |
/// |--------------|----------------------------------------------------|------------------------------|
/// | paper        | the paper's planner: H1, H2, H3, H4                | 1 : 12 : 0 : 20, gamma 1 with a model |
/// | cost-utility | Simmons / Moorehead: alpha*H1 - beta*H2            | 1 : 15 (the paper's baseline) |
/// | max-gain     | maximum information gain: H1 only                  | 1 : 0 |
/// | cost-utility-footprint | cost-utility with beta scaled to the sensor's footprint: beta x A / 49, A the footprint's area in cells (49 for the paper's 7 x 7) | 1 : 15 at A = 49 |
/// | nearest      | Yamauchi 1997: nearest frontier by path length     | - |
/// | explore-lite | ROS explore_lite's frontier cost (explore_lite.hpp) | - (potential 1e-3 : gain 1, min size 0.5 m at 0.05 m / cell) |
/// | bound        | clairvoyant one-step rollout over a base policy (needs the true map) | 1 : 15 |
/// | rollout      | the same rollout on maps hypothesised from a prior | 1 : 15 |
/// | learned      | frontier planner ranking by a learned cost-to-go   | 0 : 0 : 1 |

// clang-format on
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scout/planner/explore_lite.hpp"
#include "scout/planner/frontier_planner.hpp"
#include "scout/planner/planner.hpp"

namespace scout {

/// The one-step look-ahead of the "bound" and "rollout" planners
/// (rollout/rollout.hpp): every candidate of a decision of the base policy is
/// scored by its path plus the base policy's remaining steps, simulated.
struct LookaheadParams {
  /// The base policy: a classic planner name (paper without a model,
  /// cost-utility, max-gain, nearest, explore-lite) run with this config's
  /// frontier (or explore_lite) parameters; it gives the candidates and is
  /// rolled out.
  std::string base = "cost-utility";
  /// Rollout length after the decision [steps], 0 .. 2^30; 0 = to full
  /// coverage. A rollout cut at H steps is scored by extrapolation (rollout.hpp).
  int horizon = 0;
  int seeds = 1;    ///< rollout seeds per candidate and map (common random numbers), 1 .. 64
  int samples = 4;  ///< "rollout": hypothesised maps per decision, 1 .. 64
  /// "rollout": how unknown cells are filled: a generator name (its default
  /// parameters at the map's size) or "free" (unknown as free).
  std::string prior = "rectangles";
  /// "rollout": per-decision time budget [ms], 0 .. 1e6; 0 = none. A budget
  /// makes decisions depend on the machine's speed (not deterministic).
  double budget_ms = 0;
  int threads = 1;  ///< workers over candidates, 1 .. 256 (choices do not depend on it)
  void validate() const;
};

/// What kind of planner a registered name is.
enum class PlannerKind : std::uint8_t {
  Classic,    ///< a frontier planner, nearest or explore-lite; also a rollout base policy
  Lookahead,  ///< simulates rollouts per candidate (rollout/)
  Learned,    ///< a frontier planner ranking by a cost-to-go model
};

struct PlannerConfig {
  std::string name = "paper";
  /// Ignored by "nearest" and "explore-lite" but for its connectivity.
  FrontierPlannerParams frontier;
  LookaheadParams lookahead;       ///< used by "bound" and "rollout" only
  ExploreLiteParams explore_lite;  ///< used by "explore-lite" only (and as a base policy)
  void validate() const;
  /// Whether the planner reads the frontier planner's parameters (weights,
  /// sampling, H4 options): every planner but "nearest" and "explore-lite".
  [[nodiscard]] bool usesFrontierParams() const noexcept;
  /// Whether this planner needs a FutureReturnModel: "learned" always, the
  /// others when gamma > 0.
  [[nodiscard]] bool needsModel() const noexcept;
  /// "bound" and "rollout": the planner runs simulations (rollout/).
  [[nodiscard]] bool isLookahead() const noexcept;
};

std::vector<std::string> plannerNames();
/// Defaults of a named planner (the table above); throws ParameterError for an
/// unknown name. `with_model`: the planner is given an H3 model and no explicit
/// gamma, so it takes the table's gamma for that case (the paper's planner:
/// gamma = 1; the others keep theirs).
PlannerConfig defaultPlannerConfig(const std::string& name, bool with_model = false);
/// The kind of a registered planner; throws ParameterError for an unknown name.
PlannerKind plannerKind(const std::string& name);
/// The classic planners and their base policies; the look-ahead planners
/// ("bound", "rollout") are built by makeExplorationPlanner (rollout/), which
/// can hand them a map. "learned" is the frontier planner with a cost-to-go
/// model in the H3 slot (learn/cost_to_go_model.hpp).
std::vector<std::string> classicPlannerNames();
/// Builds the planner. `h3` may be null when gamma is 0; it must outlive the
/// planner. Throws ParameterError for "bound" and "rollout" (they need
/// makeExplorationPlanner).
std::unique_ptr<Planner> makePlanner(const PlannerConfig& config, const SensorModel& sensor,
                                     FutureReturnModel* h3 = nullptr);
/// "cost-utility-footprint": the factor its beta is multiplied by, A / 49
/// with A the area of the sensor's footprint [cells] (square and circle: its
/// cells; the laser: the sector pi range^2 fov / 360 it can reach), so that a
/// step costs the same share of a scan as 15 cells do of the paper's 7 x 7.
double footprintBetaScale(const SensorModel& sensor);

}  // namespace scout

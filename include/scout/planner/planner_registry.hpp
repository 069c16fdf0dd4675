#pragma once
/// Planners by name: the one table of them (kPlanners in planner_registry.cpp)
/// and the only code that knows their names. Each entry carries the traits
/// that the rest of scout asks about (which parameters it reads, which model it
/// takes and the shipped default, whether it needs the true map) and a factory;
/// the look-ahead planners' factories are registered by rollout/, which is
/// above this layer, and `makePlanner` (rollout/planner_factory.hpp) builds
/// them all. plannerTable() lists the entries, with a one-line summary and the
/// source of each, for help texts and documentation.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "scout/heuristic/future_return.hpp"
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

/// The parameter block a planner reads besides its connectivity.
enum class PlannerParamBlock : std::uint8_t {
  Frontier,     ///< FrontierPlannerParams: weights, sampling, H4 options
  ExploreLite,  ///< ExploreLiteParams
  None,         ///< the connectivity only (nearest)
};

/// The model a planner takes in its H3 slot.
enum class PlannerModel : std::uint8_t {
  None,      ///< no model (nearest, explore-lite)
  H3,        ///< an optional H3 model, read when gamma > 0
  CostToGo,  ///< a cost-to-go model, required (learn/cost_to_go_model.hpp)
};

struct PlannerConfig;

/// What a planner may be handed besides its config; each must outlive it.
struct PlannerResources {
  FutureReturnModel* h3 = nullptr;       ///< H3, or the cost-to-go model of "learned"
  const OccupancyGrid* truth = nullptr;  ///< the true map: needs_truth planners read it
  /// The episode's end rule (EpisodeParams::done_unexplored), which "bound"
  /// rolls out to [cells]; 0: every cell of C.
  std::int64_t done_unexplored = 0;
};

/// Builds a planner from a validated config; throws ParameterError for a
/// missing resource.
using PlannerFactory = std::unique_ptr<Planner> (*)(const PlannerConfig&, const SensorModel&,
                                                    const PlannerResources&);

/// One entry of the table.
struct PlannerTraits {
  const char* name = nullptr;
  const char* summary = nullptr;  ///< what it is, in one line
  const char* source = nullptr;   ///< where it comes from
  PlannerKind kind = PlannerKind::Classic;
  PlannerParamBlock params = PlannerParamBlock::Frontier;
  HeuristicWeights weights{};  ///< alpha : beta : gamma : delta
  /// The H3 weight it takes when it is given a model and no explicit gamma:
  /// where "the paper's planner with a model means gamma = 1" is stated.
  double model_gamma = 0;
  PlannerModel model = PlannerModel::H3;
  /// The shipped model (relative to shareDir(), core/data_dir.hpp) a run
  /// gives it when none is named, or nullptr. For a CostToGo model it is the
  /// default everywhere; for an H3 model only the CLI and Python take it, and
  /// only without an explicit gamma (an experiment config without a model
  /// means gamma = 0, so that stored jobs keep their meaning).
  const char* shipped_model = nullptr;
  bool needs_truth = false;         ///< it reads the true map (PlannerResources::truth)
  bool single_candidate = false;    ///< every decision has one candidate (its choice)
  bool samples_prior_maps = false;  ///< look-ahead on maps drawn from LookaheadParams::prior
  /// Null for the look-ahead planners until rollout/ registers theirs
  /// (makePlanner does before its first build).
  PlannerFactory factory = nullptr;
};

/// Every registered planner, in the table's order.
std::span<const PlannerTraits> plannerTable();
/// The entry of `name`; throws ParameterError for an unknown name.
const PlannerTraits& plannerTraits(const std::string& name);
/// Sets the factory of a registered planner (rollout/ for its planners).
void registerPlannerFactory(const std::string& name, PlannerFactory factory);

struct PlannerConfig {
  std::string name = "paper";
  /// Ignored by "nearest" and "explore-lite" but for its connectivity.
  FrontierPlannerParams frontier;
  LookaheadParams lookahead;       ///< used by the look-ahead planners only
  ExploreLiteParams explore_lite;  ///< used by "explore-lite" only (and as a base policy)
  void validate() const;
  /// The table's entry of `name`; throws ParameterError for an unknown name.
  [[nodiscard]] const PlannerTraits& traits() const { return plannerTraits(name); }
  /// Whether the planner reads the frontier planner's parameters (weights,
  /// sampling, H4 options): every planner but "nearest" and "explore-lite".
  [[nodiscard]] bool usesFrontierParams() const noexcept;
  /// Whether explore_lite is read: by the planner, or by a look-ahead
  /// planner's base policy.
  [[nodiscard]] bool usesExploreLiteParams() const noexcept;
  /// Whether the planner has an H3 slot a model file can be given to.
  [[nodiscard]] bool takesModel() const noexcept;
  /// Whether this planner needs a FutureReturnModel: a CostToGo planner
  /// always, the others when gamma > 0.
  [[nodiscard]] bool needsModel() const noexcept;
  /// The look-ahead planners: the planner runs simulations (rollout/).
  [[nodiscard]] bool isLookahead() const noexcept;
  /// Whether every decision has one candidate: the planner's, or for a
  /// look-ahead planner its base policy's.
  [[nodiscard]] bool singleCandidate() const noexcept;
};

std::vector<std::string> plannerNames();
/// Defaults of a named planner (the table); throws ParameterError for an
/// unknown name. `with_model`: the planner is given an H3 model and no explicit
/// gamma, so it takes the table's gamma for that case (the paper's planner:
/// gamma = 1; the others keep theirs).
PlannerConfig defaultPlannerConfig(const std::string& name, bool with_model = false);
/// The kind of a registered planner; throws ParameterError for an unknown name.
PlannerKind plannerKind(const std::string& name);
/// The classic planners: the base policies of the look-ahead planners.
std::vector<std::string> classicPlannerNames();
/// "cost-utility-footprint": the factor its beta is multiplied by, A / 49
/// with A the area of the sensor's footprint [cells] (square and circle: its
/// cells; the laser: the sector pi range^2 fov / 360 it can reach), so that a
/// step costs the same share of a scan as 15 cells do of the paper's 7 x 7.
double footprintBetaScale(const SensorModel& sensor);

}  // namespace scout

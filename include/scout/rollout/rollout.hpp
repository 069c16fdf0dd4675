#pragma once
/// One-step look-ahead by simulation: each candidate of a decision is scored by
/// following its path on a map, then running the base policy from there until
/// every cell of C is explored (or a horizon), with the steps counted. On the
/// true map this is the clairvoyant rollout bound (clairvoyant_planner.hpp);
/// on maps hypothesised from a prior it is the deployable rollout planner
/// (rollout_planner.hpp); it also labels cost-to-go datasets (learn/).
///
/// Cost of one rollout [steps]: the steps simulated, s. When the rollout stops
/// at the horizon H (or the base policy finds no frontier) with u cells of C
/// still unexplored, after g cells of C were gained during the rollout, the
/// remaining steps are extrapolated (RolloutTerminal):
///   own rate       cost = s + u * s / max(g, 1), each rollout at its own rate
///                  (the default);
///   decision rate  cost = s + u / rho, rho = (sum of g) / (sum of s) over the
///                  decision's stopped rollouts, one rate for all of its
///                  candidates: they then differ by the cells they left
///                  unexplored, not by the noise of each one's early rate
///                  (labels of horizon-cut datasets, learn/dataset.hpp).
/// A candidate's cost is the mean over its rollout seeds.
///
/// Seeds: rollout m of every candidate runs the base policy with
/// Rng(deriveSeed(seed, m)) (common random numbers: candidates differ only by
/// their first path). Workers take candidates in any order but write each
/// candidate's own slot, so costs never depend on the thread count.

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "scout/heuristic/candidate.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/world/belief.hpp"
#include "scout/world/coverage.hpp"
#include "scout/world/sensor.hpp"

namespace scout {

/// How a stopped rollout's remaining steps are estimated (file comment).
enum class RolloutTerminal { OwnRate, DecisionRate };
/// "own-rate", "decision-rate"; the parse throws ParameterError naming `what`.
const char* rolloutTerminalName(RolloutTerminal terminal) noexcept;
RolloutTerminal parseRolloutTerminal(std::string_view text, std::string_view what);

/// The outcome of a candidate's rollouts.
struct RolloutCost {
  double cost = 0;   ///< mean estimated total steps from the decision [steps]
  double steps = 0;  ///< mean steps actually simulated [steps]
  bool cut = false;  ///< some rollout stopped before covering C
};

/// A map to roll out on with its coverage target.
struct RolloutMap {
  const OccupancyGrid& map;
  const CoverageTarget& target;
};

class RolloutEvaluator {
 public:
  /// `base` is the rolled-out policy (a classic planner config, validated);
  /// sensor and connectivity are the episode's.
  RolloutEvaluator(const PlannerConfig& base, const SensorModel& sensor, int horizon, int seeds,
                   int threads);
  ~RolloutEvaluator();
  RolloutEvaluator(const RolloutEvaluator&) = delete;
  RolloutEvaluator& operator=(const RolloutEvaluator&) = delete;

  /// Rollout costs of the reachable candidates from (belief, agent) on `world`
  /// with the rollout seeds derived from `seed`. Unreachable candidates get
  /// cost +infinity. `costs` has one slot per candidate.
  void evaluate(const RolloutMap& world, const Belief& belief, Cell agent,
                std::span<const Candidate> candidates, std::uint64_t seed,
                std::span<RolloutCost> costs);
  /// The cost of one rollout: follow `path` from (belief, agent), then the base
  /// policy seeded with `rollout_seed`.
  double rolloutOnce(const RolloutMap& world, const Belief& belief, Cell agent,
                     std::span<const Cell> path, std::uint64_t rollout_seed, std::size_t worker = 0,
                     std::int64_t* simulated_steps = nullptr);

  /// Plain rollouts: the base policy evaluates every candidate of every
  /// decision, as in an episode. By default it is asked for its choice only
  /// (PlanningContext::best_only), which gives the same rollouts faster; the
  /// plain ones are the reference that tests compare them with.
  void setPlain(bool plain) noexcept { plain_ = plain; }
  [[nodiscard]] bool plain() const noexcept { return plain_; }
  void setTerminal(RolloutTerminal terminal) noexcept { terminal_ = terminal; }
  [[nodiscard]] RolloutTerminal terminal() const noexcept { return terminal_; }
  [[nodiscard]] int horizon() const noexcept { return horizon_; }
  [[nodiscard]] int seeds() const noexcept { return seeds_; }
  [[nodiscard]] int threads() const noexcept { return threads_; }
  /// Base-policy decisions simulated since construction, all workers.
  [[nodiscard]] std::uint64_t simulatedDecisions() const noexcept;

 private:
  struct Worker;
  PlannerConfig base_;
  Footprint footprint_;
  int horizon_;
  int seeds_;
  int threads_;
  RolloutTerminal terminal_ = RolloutTerminal::OwnRate;
  bool plain_ = false;
  std::vector<std::unique_ptr<Worker>> workers_;
  /// What one rollout reached: its steps, and for a stopped one the cells of C
  /// still unexplored and those gained on the way.
  struct Trace {
    double steps = 0, unexplored = 0, gained = 0;
    bool done = false;
  };
  Trace trace(const RolloutMap& world, const Belief& belief, Cell agent, std::span<const Cell> path,
              std::uint64_t rollout_seed, std::size_t worker);
};

/// Index of the reachable candidate with the lowest cost; ties go to
/// `preferred` (the base policy's choice) and then to the lower index. -1 when
/// no candidate has a finite cost.
int cheapestCandidate(std::span<const Candidate> candidates, std::span<const RolloutCost> costs,
                      int preferred);

}  // namespace scout

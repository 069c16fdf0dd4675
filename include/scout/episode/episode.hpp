#pragma once
/// Running one exploration episode: decide, follow the path step by step with a
/// scan after every step, replan when the next cell turns out to be occupied,
/// stop when every cell of C is explored.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scout/planner/planner.hpp"
#include "scout/world/coverage.hpp"
#include "scout/world/sensor.hpp"

namespace scout {

enum class ExecutionMode : std::uint8_t {
  FollowPath,       ///< paper default: follow the whole chosen path
  RecedingHorizon,  ///< replan after every step
};
const char* toString(ExecutionMode mode) noexcept;
/// Parses "follow" or "receding"; throws ParameterError otherwise.
ExecutionMode parseExecutionMode(const std::string& name);

struct EpisodeParams {
  SensorModel sensor;
  Connectivity connectivity = Connectivity::Four;
  ExecutionMode mode = ExecutionMode::FollowPath;
  /// Step cap; 0 means 20 * width * height [steps], else 1 .. 2^40.
  std::int64_t max_steps = 0;
  std::uint64_t seed = 1;  ///< seeds the episode's RNG (frontier sampling)
  /// The end rule (CoverageTarget::done_unexplored): the episode ends when at
  /// most this many free cells of C are unexplored [cells], 0 .. 2^40; 0: when
  /// every cell of C is explored (the paper's rule).
  std::int64_t done_unexplored = 0;
  void validate() const;
};

/// The step cap of an episode on a width x height map [steps]: `max_steps`,
/// or 20 W H when it is 0. The one place of the rule: episodes, the stepper,
/// rollouts (their horizon 0), the CLI's parameters and Python use it.
[[nodiscard]] constexpr std::int64_t stepCap(std::int64_t max_steps, int width,
                                             int height) noexcept {
  return max_steps != 0 ? max_steps : std::int64_t{20} * width * height;
}

/// Travel distance [cells] of `steps` steps of which `diagonal` are diagonal:
/// 1 per straight step, sqrt(2) per diagonal one (computed from the two
/// counts, so it is the same number wherever it is computed).
[[nodiscard]] inline double travelDistance(std::int64_t steps, std::int64_t diagonal) noexcept {
  return static_cast<double>(steps - diagonal) + static_cast<double>(diagonal) * 1.4142135623730951;
}

/// How an episode ended. The names (toString) are stored in results databases
/// and never change; a new kind of failure is a new value at the end.
enum class EpisodeStatus : std::uint8_t {
  NotFinished,          ///< still running (a record being filled)
  Success,              ///< every cell of C explored (or the end rule met)
  StepCap,              ///< the step cap was reached first
  NoReachableFrontier,  ///< a decision found no reachable frontier point
  NoStartCell,          ///< the map has no free cell to start from (experiments)
};
/// "not_finished", "success", "step_cap", "no_reachable_frontier", "no_start_cell".
const char* toString(EpisodeStatus status) noexcept;
/// The inverse of toString; nullopt for any other text.
std::optional<EpisodeStatus> parseEpisodeStatus(std::string_view name) noexcept;

/// Everything measured in one episode.
struct EpisodeRecord {
  EpisodeStatus status = EpisodeStatus::NotFinished;
  std::string failure;              ///< the failure's detail ("" on success)
  std::int64_t steps = 0;           ///< [steps]
  std::int64_t diagonal_steps = 0;  ///< of which diagonal (8-connected motion)
  std::int64_t decisions = 0;
  std::int64_t replans = 0;     ///< paths abandoned because the next cell was occupied
  std::int64_t fallbacks = 0;   ///< decisions that used the plain frontier
  std::int64_t exhaustive = 0;  ///< decisions where no sampled point was reachable
  std::int64_t expansions = 0;  ///< search nodes expanded, all decisions
  double wall_time_s = 0;       ///< [s]
  double decision_time_s = 0;   ///< total time inside decide() [s]
  std::size_t coverable = 0;    ///< |C| [cells]
  std::size_t reachable = 0;    ///< |R| [cells]
  /// Explored cells of C after each step; covered[0] is after the first scan.
  std::vector<std::uint32_t> covered;
  /// Agent positions, trajectory[0] = start; steps == trajectory.size() - 1.
  std::vector<Cell> trajectory;
  /// First step reaching 90 / 95 / 99 / 100 % of C, -1 if never reached.
  std::array<std::int64_t, 4> steps_to{-1, -1, -1, -1};

  [[nodiscard]] bool success() const noexcept { return status == EpisodeStatus::Success; }
  /// Travel distance [cells]: 1 per straight step, sqrt(2) per diagonal one.
  [[nodiscard]] double travel() const noexcept { return travelDistance(steps, diagonal_steps); }
  /// Ends the record as failed: `why` is not Success, `detail` says what happened.
  void fail(EpisodeStatus why, std::string detail);

  [[nodiscard]] double coverage() const noexcept {
    return coverable == 0 || covered.empty()
               ? 1.0
               : static_cast<double>(covered.back()) / static_cast<double>(coverable);
  }
  [[nodiscard]] double meanDecisionTimeUs() const noexcept {
    return decisions == 0 ? 0 : decision_time_s * 1e6 / static_cast<double>(decisions);
  }
};

inline constexpr std::array<double, 4> kCoverageMilestones{0.90, 0.95, 0.99, 1.0};

/// Watches an episode (pictures, progress); every hook is optional.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual void onDecision(const Decision& /*decision*/, const Belief& /*belief*/, Cell /*agent*/,
                          std::int64_t /*step*/) {}
  virtual void onStep(const Belief& /*belief*/, Cell /*agent*/, std::int64_t /*step*/,
                      std::size_t /*covered*/, std::size_t /*coverable*/) {}
  /// Called once, after the last step, with the finished record.
  virtual void onEnd(const Belief& /*belief*/, Cell /*agent*/, const EpisodeRecord& /*record*/) {}
};

/// Runs one episode from `start`: an EpisodeStepper (stepper.hpp) that follows
/// the planner's choice at every decision. Throws ParameterError for bad
/// parameters or a start cell that is not free; a run that cannot finish
/// returns a failed record.
EpisodeRecord runEpisode(const OccupancyGrid& truth, Cell start, Planner& planner,
                         const EpisodeParams& params, EpisodeObserver* observer = nullptr);

}  // namespace scout

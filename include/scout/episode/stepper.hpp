#pragma once
/// An episode one decision at a time, for a caller that makes the choice
/// itself (a learning agent, the Python ExplorationEnv).
///
/// decide() runs the planner and keeps its decision; follow(i) then walks
/// candidate i's path with Exploration::follow, as runEpisode walks the
/// planner's choice (a scan after every step; stop at a newly seen obstacle, at
/// full coverage, at the step cap, or after one step in receding-horizon mode).
/// runEpisode is this stepper following decision().chosen at every decision:
/// the one episode loop. goTo(target) is the second kind of action: a
/// shortest path on the belief (unknown as free) to any cell, walked the same way.

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "scout/episode/episode.hpp"
#include "scout/episode/exploration.hpp"
#include "scout/search/astar.hpp"

namespace scout {

class EpisodeStepper {
 public:
  /// Starts the episode (first scan) at `start`. Throws ParameterError for bad
  /// parameters or a start cell that is not free. `truth` and `planner` must
  /// outlive the stepper.
  /// `observer` (may be null) sees every step, decision and the end, as in
  /// runEpisode; it must outlive the stepper.
  EpisodeStepper(const OccupancyGrid& truth, Cell start, Planner& planner,
                 const EpisodeParams& params, EpisodeObserver* observer = nullptr);
  EpisodeStepper(const EpisodeStepper&) = delete;
  EpisodeStepper& operator=(const EpisodeStepper&) = delete;

  /// True once every cell of C is explored, the step cap is reached or a
  /// decision found no reachable frontier.
  [[nodiscard]] bool done() const noexcept { return done_; }
  /// Every cell of C explored.
  [[nodiscard]] bool success() const noexcept { return world_->done(); }
  /// The step cap ended the episode.
  [[nodiscard]] bool capped() const noexcept { return capped_; }

  /// Runs the planner on the current belief and keeps the decision. A decision
  /// without a reachable candidate ends the episode (a failed record, as in
  /// runEpisode). Throws scout::Error when the episode is done.
  const Decision& decide();
  /// The last decision (empty before the first decide()).
  [[nodiscard]] const Decision& decision() const noexcept { return decision_; }

  /// Follows candidate `index` of the last decision. Returns the steps taken.
  /// Throws ParameterError for an index outside the candidates, scout::Error
  /// when there is no decision to act on.
  std::int64_t follow(std::size_t index);
  /// Walks a shortest path on the belief (unknown as free) to `target`.
  /// Returns the steps taken, or -1 (nothing happens) when the target is
  /// outside the map, known occupied, unreachable or the agent's own cell.
  std::int64_t goTo(Cell target);

  [[nodiscard]] const Belief& belief() const noexcept { return world_->belief(); }
  [[nodiscard]] Cell agent() const noexcept { return world_->agent(); }
  [[nodiscard]] const OccupancyGrid& truth() const noexcept { return truth_; }
  /// Explored cells of C now [cells], and |C| [cells].
  [[nodiscard]] std::size_t covered() const noexcept { return world_->covered(); }
  [[nodiscard]] std::size_t coverable() const noexcept { return target_.coverable_count; }
  /// The record so far; success, failure and wall time are final once done().
  [[nodiscard]] const EpisodeRecord& record() const noexcept { return record_; }
  /// Moves the record out (runEpisode's result); the stepper is spent.
  [[nodiscard]] EpisodeRecord releaseRecord() noexcept { return std::move(record_); }

 private:
  std::int64_t walk(const std::vector<Cell>& path);
  void note();
  void finish();

  double started_s_;  // first: the wall time counts the set-up, as it always did
  const OccupancyGrid& truth_;
  Planner& planner_;
  EpisodeObserver* observer_;
  EpisodeParams params_;
  CoverageTarget target_;
  Footprint footprint_;
  std::optional<Exploration> world_;
  Rng rng_;
  std::array<std::size_t, 4> milestone_{};
  std::int64_t cap_ = 0;
  EpisodeRecord record_;
  Decision decision_;
  bool pending_ = false;
  bool done_ = false;
  bool capped_ = false;
  search::AStar astar_;
  search::PassabilityGrid passable_;
  search::PathResult path_;
};

}  // namespace scout

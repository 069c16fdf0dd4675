#pragma once
/// One search from a start to many goals: exact shortest-path lengths and the
/// paths themselves, with the same tie-breaking rule as AStar (see astar.hpp), so
/// each path equals the one a per-goal AStar returns. Breadth-first for
/// 4-connected unit costs, Dijkstra for octile costs; stops as soon as every
/// reachable goal is settled.
///
/// On large maps a few goals can lie much farther than the rest (the random
/// frontier points of a decision), and a search that floods the map up to them
/// costs far more than one A* each: the 4-connected search therefore stops once
/// every goal left is more than twice the settled radius away (Manhattan), and
/// finds each of those with AStar. The paths are the same either way.
///
/// Goals may repeat and may equal the start (found, length 0, empty path); a goal
/// outside the grid or not passable is GoalBlocked, and every goal is
/// StartBlocked when the start is.

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "scout/search/astar.hpp"
#include "scout/search/path.hpp"

namespace scout::search {

/// Follows a bounded 4-connected run (MultiGoalSearch::run with a listener):
/// told of each goal as it is settled, it decides how far the run goes on.
class GoalListener {
 public:
  virtual ~GoalListener() = default;
  /// Goal cell `index` (row-major) is settled at `distance` [steps]; once per
  /// distinct goal cell, nearest first. Its path can be read (appendPath) now.
  virtual void goalSettled(std::size_t index, std::uint32_t distance) = 0;
  /// Whether cells at `distance` [steps] are still wanted; false ends the run
  /// before them (the goals left then read NoPath).
  virtual bool wantsDistance(std::uint32_t distance) = 0;
};

class MultiGoalSearch {
 public:
  /// Throws ParameterError when options.connectivity is neither Four nor Eight.
  explicit MultiGoalSearch(SearchOptions options = {});

  /// Settles distances from start until every goal is settled (or nothing is
  /// left). Returns the number of nodes expanded. Buffers are reused. The grid
  /// must stay alive and unchanged while the results of this run are read.
  /// Throws ParameterError for a grid of 2^32 cells or more.
  std::size_t run(const PassabilityGrid& passable, Cell start, std::span<const Cell> goals);
  /// The same, 4-connected only, reporting to `listener` as goals are settled
  /// (a goal equal to the start first, at distance 0) and stopping where it
  /// wants no more; there is no hand-over to AStar. Throws ParameterError for
  /// 8-connected options.
  std::size_t run(const PassabilityGrid& passable, Cell start, std::span<const Cell> goals,
                  GoalListener& listener);

  /// Number of goals given to the last run().
  [[nodiscard]] std::size_t goalCount() const noexcept { return goals_.size(); }
  /// Status of goals[i] of the last run(), without building the path. Throws
  /// ParameterError when i >= goalCount().
  [[nodiscard]] SearchStatus status(std::size_t i) const;
  /// Result for goals[i] of the last run(): status, length and path. Throws
  /// ParameterError when i >= goalCount().
  [[nodiscard]] PathResult result(std::size_t i) const;
  /// Path length only, without building the path [cells]; negative when unreachable
  /// (or blocked). Throws ParameterError when i >= goalCount().
  [[nodiscard]] double length(std::size_t i) const;
  /// Walks back from `goal` (which must have been settled by the last run) and
  /// appends the path, start excluded, to `out`; faster than result() in a hot loop.
  /// Throws scout::Error when `goal` was not settled.
  void appendPath(Cell goal, std::vector<Cell>& out) const;
  /// Distance of a settled cell from the start of the last run, or negative
  /// when the cell was not settled [cells]. Of the cells beyond the radius
  /// where the search handed over to AStar, only the goals are settled.
  [[nodiscard]] double distance(Cell cell) const noexcept;

  [[nodiscard]] std::size_t expansions() const noexcept { return expansions_; }
  [[nodiscard]] const SearchOptions& options() const noexcept { return options_; }

 private:
  void checkGoalIndex(std::size_t i) const;
  [[nodiscard]] bool settled(std::size_t index) const noexcept {
    if (options_.connectivity == Connectivity::Four) {
      return label_four_[padded(index)] - label_base_ < label_span();
    }
    return stamp_[index] == settled_stamp_;
  }
  /// Labels of one 4-connected run lie in [label_base_, label_base_ + span).
  [[nodiscard]] std::uint32_t label_span() const noexcept {
    return static_cast<std::uint32_t>(stamp_.size()) + 1;
  }
  /// Index of grid cell `index` in the padded layout (a blocked border of one
  /// cell around the grid) of the 4-connected labels.
  [[nodiscard]] std::size_t padded(std::size_t index) const noexcept {
    const auto width = static_cast<std::size_t>(passable_->width());
    return index + width + 3 + 2 * (index / width);
  }
  /// appendPath for 4-connected runs: detail::walkBack's rule on the labels.
  void walkBackFour(Cell goal, std::vector<Cell>& out) const;
  /// Sizes the buffers and starts a new generation of stamps.
  void beginRun(std::size_t cells);
  /// Searches until `remaining` distinct goals are settled or nothing is left.
  /// runFour may also stop when only far goals are left; it returns whether it did.
  bool runFour(std::uint32_t start_index, std::size_t remaining, GoalListener* listener);
  std::size_t runWith(const PassabilityGrid& passable, Cell start, std::span<const Cell> goals,
                      GoalListener* listener);
  void runEight(std::uint32_t start_index, std::size_t remaining);

  SearchOptions options_;
  std::size_t expansions_ = 0;
  const PassabilityGrid* passable_ = nullptr;
  Cell start_{};
  std::vector<Cell> goals_;
  std::vector<SearchStatus> goal_status_;
  // 8-connected: stamp_[i] == settled_stamp_ - 1: cell i has a tentative
  // distance this run; == settled_stamp_: its distance is final. Stamps let a
  // run start without clearing the buffers.
  std::vector<std::uint32_t> stamp_;
  std::uint32_t settled_stamp_ = 0;
  // 4-connected: label_four_[padded(i)] = label_base_ + distance [steps] for
  // the cells settled this run; one array both marks and measures, so a
  // discovery is one store. The base moves past every earlier run's labels.
  std::vector<std::uint32_t> label_four_;
  std::uint32_t label_base_ = 0;
  std::vector<std::uint8_t> open_;    // 4-connected: padded open / goal cells of a run
  std::vector<double> dist_eight_;    // 8-connected distances [cells]
  std::vector<std::uint32_t> queue_;  // breadth-first queue of padded indices
  // Dijkstra with two step costs: entries reached by a cardinal step are pushed in
  // nondecreasing distance order, and so are those reached by a diagonal step, so
  // two FIFO queues replace the priority queue.
  struct QueueEntry {
    double d;
    std::uint32_t index;
  };
  std::vector<QueueEntry> cardinal_queue_;
  std::vector<QueueEntry> diagonal_queue_;
  std::vector<std::uint8_t> is_goal_;          // all zero between runs
  std::vector<std::uint32_t> distinct_goals_;  // of the last run: indices into goals_
  // Goals found by AStar after the breadth-first search stopped early: the
  // goal's cell index and its result.
  std::vector<std::pair<std::size_t, PathResult>> far_;
  AStar astar_;
  [[nodiscard]] const PathResult* farResult(std::size_t cell_index) const noexcept;
};

}  // namespace scout::search

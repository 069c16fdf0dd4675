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

class MultiGoalSearch {
 public:
  /// Throws ParameterError when options.connectivity is neither Four nor Eight.
  explicit MultiGoalSearch(SearchOptions options = {});

  /// Settles distances from start until every goal is settled (or nothing is
  /// left). Returns the number of nodes expanded. Buffers are reused. The grid
  /// must stay alive and unchanged while the results of this run are read.
  /// Throws ParameterError for a grid of 2^32 cells or more.
  std::size_t run(const PassabilityGrid& passable, Cell start, std::span<const Cell> goals);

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
    return stamp_[index] == settled_stamp_;
  }
  /// Sizes the buffers and starts a new generation of stamps.
  void beginRun(std::size_t cells);
  /// Searches until `remaining` distinct goals are settled or nothing is left.
  /// runFour may also stop when only far goals are left; it returns whether it did.
  bool runFour(std::uint32_t start_index, std::size_t remaining);
  void runEight(std::uint32_t start_index, std::size_t remaining);

  SearchOptions options_;
  std::size_t expansions_ = 0;
  const PassabilityGrid* passable_ = nullptr;
  Cell start_{};
  std::vector<Cell> goals_;
  std::vector<SearchStatus> goal_status_;
  // stamp_[i] == settled_stamp_ - 1: cell i has a tentative distance this run;
  // == settled_stamp_: its distance is final. Stamps let a run start without
  // clearing the buffers.
  std::vector<std::uint32_t> stamp_;
  std::uint32_t settled_stamp_ = 0;
  std::vector<std::uint32_t> dist_four_;  // 4-connected distances [steps]
  std::vector<double> dist_eight_;        // 8-connected distances [cells]
  std::vector<std::uint32_t> queue_;      // breadth-first queue, one slot per cell
  std::vector<std::uint32_t> queue_x_;    // column of each queued cell: saves a division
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

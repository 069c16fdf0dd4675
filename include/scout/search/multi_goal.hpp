#pragma once
/// One search from a start to many goals: exact shortest-path lengths and the
/// paths themselves, with the same tie-breaking rule as AStar (see astar.hpp), so
/// each path equals the one a per-goal AStar returns. Breadth-first for
/// 4-connected unit costs, Dijkstra for octile costs; stops as soon as every
/// reachable goal is settled.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "scout/search/path.hpp"

namespace scout::search {

class MultiGoalSearch {
 public:
  explicit MultiGoalSearch(SearchOptions options = {});

  /// Settles distances from start until every goal is settled (or nothing is
  /// left). Returns the number of nodes expanded. Buffers are reused.
  std::size_t run(const PassabilityGrid& passable, Cell start, std::span<const Cell> goals);

  /// Result for goals[i] of the last run(): status, length and path.
  [[nodiscard]] PathResult result(std::size_t i) const;
  /// Path length only, without building the path [cells]; negative when unreachable.
  [[nodiscard]] double length(std::size_t i) const;
  /// Walks back from `goal` (which must have been settled by the last run) and
  /// appends the path, start excluded, to `out`; faster than result() in a hot loop.
  void appendPath(Cell goal, std::vector<Cell>& out) const;
  /// Distance of a settled cell from the start of the last run, or negative
  /// when the cell was not settled [cells].
  [[nodiscard]] double distance(Cell cell) const noexcept;

  [[nodiscard]] std::size_t expansions() const noexcept { return expansions_; }
  [[nodiscard]] const SearchOptions& options() const noexcept { return options_; }

 private:
  SearchOptions options_;
  std::size_t expansions_ = 0;
  const PassabilityGrid* passable_ = nullptr;
  Cell start_{};
  std::vector<Cell> goals_;
  std::vector<SearchStatus> goal_status_;
  // Reused buffers (implementation detail; see multi_goal.cpp).
  std::vector<double> dist_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
  std::vector<std::uint32_t> queue_;
  std::vector<std::uint8_t> is_goal_;
};

}  // namespace scout::search

#pragma once
/// A search from a start that stops at the nearest goals: it settles distances
/// layer by layer (breadth-first for 4-connected unit costs, Dijkstra with
/// octile costs) until the first goal is settled, then finishes that distance
/// layer, so every goal at the nearest distance is found, and stops there. A
/// nearest-frontier decision needs only these goals, and flooding on to the
/// farthest frontier cell (MultiGoalSearch) costs far more.
///
/// The distances are those MultiGoalSearch computes (the same loop, stopped
/// earlier) and appendPath() walks back by the same rule (walk_back.hpp), so the
/// path to a nearest goal equals MultiGoalSearch's and AStar's.
///
/// Goals may repeat; a goal outside the grid or not passable is never found; a
/// goal equal to the start is the only nearest goal (length 0, empty path).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "scout/search/astar.hpp"
#include "scout/search/path.hpp"

namespace scout::search {

class NearestGoalSearch {
 public:
  /// Throws ParameterError when options.connectivity is neither Four nor Eight.
  explicit NearestGoalSearch(SearchOptions options = {});

  /// Searches from `start` up to the nearest reachable goals. Returns the
  /// number of nodes expanded. Buffers are reused, so a run on a same-sized
  /// grid allocates nothing. The grid must stay alive and unchanged while the
  /// results of this run are read. Throws ParameterError for a grid of 2^32
  /// cells or more.
  std::size_t run(const PassabilityGrid& passable, Cell start, std::span<const Cell> goals);

  /// The distinct goals at the nearest distance, in the order they were
  /// settled (callers that need a tie rule apply it); empty when no goal is
  /// reachable or the start is blocked.
  [[nodiscard]] const std::vector<Cell>& nearest() const noexcept { return nearest_; }
  /// Distance of a settled cell from the start of the last run, or negative
  /// when the cell was not settled [cells]. Every goal in nearest() is settled,
  /// and so is every cell nearer than them.
  [[nodiscard]] double distance(Cell cell) const noexcept;
  /// Walks back from `goal` (settled by the last run) and appends the path,
  /// start excluded, to `out`. Throws scout::Error when `goal` was not settled.
  void appendPath(Cell goal, std::vector<Cell>& out) const;

  [[nodiscard]] std::size_t expansions() const noexcept { return expansions_; }
  [[nodiscard]] const SearchOptions& options() const noexcept { return options_; }

 private:
  [[nodiscard]] bool settled(std::size_t index) const noexcept {
    return stamp_[index] == settled_stamp_;
  }
  /// Sizes the buffers and starts a new generation of stamps.
  void beginRun(std::size_t cells);
  void runFour(std::uint32_t start_index);
  void runEight(std::uint32_t start_index);

  SearchOptions options_;
  std::size_t expansions_ = 0;
  const PassabilityGrid* passable_ = nullptr;
  Cell start_{};
  std::vector<Cell> nearest_;
  // As in MultiGoalSearch: stamp_[i] == settled_stamp_ - 1: a tentative
  // distance this run; == settled_stamp_: final.
  std::vector<std::uint32_t> stamp_;
  std::uint32_t settled_stamp_ = 0;
  // Buffers read only where this run wrote them, so they are left
  // uninitialised: a large block's pages are then touched only where the
  // search goes, not zero-filled for the whole map on the first run.
  std::size_t cells_ = 0;                       // the size of the buffers below
  std::unique_ptr<std::uint32_t[]> dist_four_;  // 4-connected distances [steps]
  std::unique_ptr<double[]> dist_eight_;        // 8-connected distances [cells]
  std::unique_ptr<std::uint32_t[]> queue_;      // breadth-first queue, one slot per cell
  std::unique_ptr<std::uint32_t[]> queue_x_;    // column of each queued cell: saves a division
  // The two FIFO queues of MultiGoalSearch's Dijkstra (cardinal and diagonal
  // steps each push in nondecreasing distance order).
  struct QueueEntry {
    double d;
    std::uint32_t index;
  };
  std::vector<QueueEntry> cardinal_queue_;
  std::vector<QueueEntry> diagonal_queue_;
  std::vector<std::uint8_t> is_goal_;  // all zero between runs
};

}  // namespace scout::search

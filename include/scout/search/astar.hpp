#pragma once
/// A* from one start to one goal on a passability grid.
///
/// Tie-breaking (shared with MultiGoalSearch, so both return the same path): the
/// search settles exact distances g from the start for every cell on any shortest
/// path (it keeps expanding until the smallest f in the open list exceeds the goal's
/// length), then walks back from the goal, each time to the first neighbour in
/// kNeighbourOffsets order (the first four for Connectivity::Four) that is settled,
/// can step to the current cell, and has g equal to g(current) minus the step cost
/// (exactly for 4-connected integer distances, within 1e-9 for octile costs).
///
/// Heuristic: Manhattan for Connectivity::Four (unit steps), octile for
/// Connectivity::Eight (diagonal steps cost sqrt(2), no corner cutting).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "scout/search/path.hpp"

namespace scout::search {

class AStar {
 public:
  /// Throws ParameterError when options.connectivity is neither Four nor Eight.
  explicit AStar(SearchOptions options = {});

  /// Shortest path from start to goal. Buffers are kept between calls, so reuse
  /// one AStar object for many searches on same-sized grids. Throws
  /// ParameterError for a grid of 2^32 cells or more.
  PathResult find(const PassabilityGrid& passable, Cell start, Cell goal);
  /// As find() above, but writes into `result`, reusing its path's capacity.
  void find(const PassabilityGrid& passable, Cell start, Cell goal, PathResult& result);

  /// Nodes expanded by the last call to find().
  [[nodiscard]] std::size_t expansions() const noexcept { return expansions_; }
  [[nodiscard]] const SearchOptions& options() const noexcept { return options_; }

 private:
  /// Sizes the buffers for `cells` cells and starts a new generation of stamps.
  void beginSearch(std::size_t cells);
  /// Searches; returns whether the goal was reached, with g set along the way.
  bool searchFour(const PassabilityGrid& passable, Cell start, Cell goal);
  bool searchEight(const PassabilityGrid& passable, Cell start, Cell goal);

  SearchOptions options_;
  std::size_t expansions_ = 0;
  // Per-cell search state, g and stamp side by side (one cache line per visit).
  // stamp == open_stamp_: g is valid this search; == open_stamp_ + 1: the cell is
  // settled. Stamps let a search start without clearing the buffers.
  struct FourNode {
    std::uint32_t g = 0;  // [steps]
    std::uint32_t stamp = 0;
  };
  struct EightNode {
    double g = 0.0;  // [cells]
    std::uint32_t stamp = 0;
  };
  std::vector<FourNode> four_;    // used with Connectivity::Four
  std::vector<EightNode> eight_;  // used with Connectivity::Eight
  std::uint32_t open_stamp_ = 0;
  // 4-connected: f only takes the values F and F + 2 at any time (Manhattan
  // changes by exactly 1 per step), so two stacks replace the priority queue.
  std::vector<std::uint32_t> bucket_now_;
  std::vector<std::uint32_t> bucket_next_;
  // 8-connected: a ring of buckets on f and a stack of cells whose f equals the f
  // being expanded, in place of a heap (see searchEight in astar.cpp).
  struct OpenEntry {
    double f;
    std::uint32_t index;
  };
  static constexpr std::size_t kBucketCount = 8;
  static constexpr double kBucketScale = 2.0;  // buckets per unit of f
  std::array<std::vector<OpenEntry>, kBucketCount> buckets_;
  std::vector<std::uint32_t> same_f_;
};

}  // namespace scout::search

#pragma once
/// A* from one start to one goal on a passability grid.
///
/// Tie-breaking (shared with MultiGoalSearch, so both return the same path): the
/// path walks back from the goal, each time to the first neighbour in
/// kNeighbourOffsets order (the first four for Connectivity::Four) that can step
/// to the current cell and whose distance from the start is the current cell's
/// minus the step cost (exactly for 4-connected integer distances, within 1e-9
/// for octile costs).
///
/// That rule needs the distance of every cell the walk asks about. Octile: the
/// search settles every cell with f up to the goal's length before the walk.
/// 4-connected: once the goal is settled, every cell with f below the length D
/// is. The search then goes on through cells of f = D for as many expansions
/// again: where walls leave few ties, that settles all of them and the walk
/// needs nothing else. Otherwise (in open space the ties fill the box between
/// start and goal) a cell the walk asks about whose f would be exactly D is
/// decided on demand by a search back toward the start over cells of f = D
/// (see onTiedPath in astar.cpp). The walk is the same either way; only far
/// fewer cells are settled where many shortest paths tie.
///
/// Heuristic: Manhattan for Connectivity::Four (unit steps), octile for
/// Connectivity::Eight (diagonal steps cost sqrt(2), no corner cutting).

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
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

  /// Nodes expanded by the last call to find() (4-connected: with the cells the
  /// walk back decided on demand).
  [[nodiscard]] std::size_t expansions() const noexcept { return expansions_; }
  [[nodiscard]] const SearchOptions& options() const noexcept { return options_; }
  /// 4-connected: whether the last find() settled every cell with f equal to
  /// the length, so that its walk back decided nothing on demand (for tests).
  [[nodiscard]] bool settledEveryTie() const noexcept { return ties_settled_; }

 private:
  /// Sizes the buffers for `cells` cells and starts a new generation of stamps.
  void beginSearch(std::size_t cells);
  /// Searches; returns whether the goal was reached, with g set along the way.
  bool searchFour(const PassabilityGrid& passable, Cell start, Cell goal);
  /// 4-connected, after searchFour: whether cell n's distance from `start` is
  /// exactly length - |n - goal| (Manhattan), i.e. whether n lies on a shortest
  /// path with f = length. Settles n (and the cells that prove it) when so,
  /// marks the cells it rules out. n must be passable.
  bool onTiedPath(const PassabilityGrid& passable, Cell start, Cell goal, std::uint32_t length,
                  std::uint32_t n);
  bool searchEight(const PassabilityGrid& passable, Cell start, Cell goal);

  SearchOptions options_;
  std::size_t expansions_ = 0;
  // Per-cell search state, g and stamp side by side (one cache line per visit).
  // stamp == open_stamp_: g is valid this search; == open_stamp_ + 1: the cell is
  // settled; == open_stamp_ + 2 (4-connected): ruled out of the shortest paths
  // with f = length. Stamps let a search start without clearing the buffers.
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
  std::vector<std::pair<std::uint32_t, std::uint8_t>> tied_stack_;  // onTiedPath: cell, next k
  bool ties_settled_ = false;  // searchFour settled every cell with f = length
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

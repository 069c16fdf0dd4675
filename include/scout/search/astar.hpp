#pragma once
/// A* from one start to one goal on a passability grid.
///
/// Tie-breaking (shared with MultiGoalSearch, so both return the same path): the
/// search settles exact distances g from the start for every cell on any shortest
/// path (it keeps expanding until the smallest f in the open list exceeds the goal's
/// length), then walks back from the goal, each time to the first neighbour in
/// kNeighbourOffsets order that is settled, can step to the current cell, and has
/// g equal to g(current) minus the step cost (within 1e-9 for octile costs).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "scout/search/path.hpp"

namespace scout::search {

class AStar {
 public:
  explicit AStar(SearchOptions options = {});

  /// Shortest path from start to goal. Buffers are kept between calls, so reuse
  /// one AStar object for many searches on same-sized grids.
  PathResult find(const PassabilityGrid& passable, Cell start, Cell goal);

  /// Nodes expanded by the last call to find().
  [[nodiscard]] std::size_t expansions() const noexcept { return expansions_; }
  [[nodiscard]] const SearchOptions& options() const noexcept { return options_; }

 private:
  SearchOptions options_;
  std::size_t expansions_ = 0;
  // Reused buffers (implementation detail; see astar.cpp).
  std::vector<double> g_;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint8_t> closed_;
  std::uint32_t generation_ = 0;
  struct OpenEntry {
    double f;
    double g;
    std::uint32_t index;
  };
  std::vector<OpenEntry> open_;
};

}  // namespace scout::search

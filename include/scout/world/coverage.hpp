#pragma once
/// What the agent has to cover: the reachable set R and the coverable set C.

#include <cstddef>

#include "scout/grid/grid.hpp"

namespace scout {

/// R: free cells connected to the start by the motion model. C: R plus every
/// in-grid cell 8-adjacent to a cell of R (the free space and the walls bounding
/// it). Coverage is complete when every cell of C is explored.
struct CoverageTarget {
  Mask reachable;
  Mask coverable;
  std::size_t reachable_count = 0;
  std::size_t coverable_count = 0;
  std::size_t coverable_free_count = 0;  ///< free cells of C [cells]
  /// The end rule: an exploration is done when at most this many free cells of
  /// C are unexplored (the learned-exploration literature's rule, 250 pixels
  /// at 640 x 480); 0: when every cell of C is explored, walls included.
  std::size_t done_unexplored = 0;
};

/// Computes R and C; both empty when the start is not a free cell.
/// `done_unexplored`: the end rule above.
CoverageTarget coverageTarget(const OccupancyGrid& truth, Cell start, Connectivity connectivity,
                              std::size_t done_unexplored = 0);

/// Number of cells of C that `explored` marks.
std::size_t coveredCount(const Mask& explored, const CoverageTarget& target);

}  // namespace scout

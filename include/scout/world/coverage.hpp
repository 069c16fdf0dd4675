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
};

/// Computes R and C; both empty when the start is not a free cell.
CoverageTarget coverageTarget(const OccupancyGrid& truth, Cell start, Connectivity connectivity);

/// Number of cells of C that `explored` marks.
std::size_t coveredCount(const Mask& explored, const CoverageTarget& target);

}  // namespace scout

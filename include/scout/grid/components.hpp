#pragma once
/// Connected components of the free cells of a truth map.

#include <cstdint>
#include <vector>

#include "scout/grid/grid.hpp"

namespace scout {

/// Free-space components under a motion model.
struct Components {
  /// Component id of every cell, -1 for occupied cells. Ids are numbered in
  /// row-major order of each component's first cell.
  Grid<std::int32_t> label;
  /// Cell count of each component, indexed by id.
  std::vector<std::size_t> sizes;

  [[nodiscard]] std::size_t count() const noexcept { return sizes.size(); }
  /// Id of the largest component (the lowest id among equals), -1 if none.
  [[nodiscard]] std::int32_t largest() const noexcept;
};

/// Labels the free components of `truth` (Free cells; anything else blocks).
Components freeComponents(const OccupancyGrid& truth,
                          Connectivity connectivity = Connectivity::Four);

/// Cells reachable from `start` through Free cells under the motion model, as a
/// 0/1 mask; all zero when the start is not free.
Mask reachableFrom(const OccupancyGrid& truth, Cell start, Connectivity connectivity);

}  // namespace scout

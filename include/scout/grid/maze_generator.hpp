#pragma once
/// Structured maps: a perfect maze (depth-first backtracker on a lattice of
/// corridor cells), optionally braided by removing a fraction of the walls left.

#include <cstdint>

#include "scout/grid/grid.hpp"

namespace scout {

struct MazeParams {
  int width = 50;            ///< [cells], 3 .. 16384
  int height = 50;           ///< [cells], 3 .. 16384
  int corridor_width = 2;    ///< [cells], 1 .. 64
  int wall_thickness = 1;    ///< [cells], 1 .. 64
  double loop_fraction = 0;  ///< fraction of remaining inner walls opened, 0 .. 1
  /// Throws ParameterError naming the first bad parameter and its allowed range.
  void validate() const;
};

/// Generates a maze; the lattice is anchored at the top-left, cells beyond the
/// last full lattice cell are wall. All free cells form one 4-connected component.
OccupancyGrid generateMaze(const MazeParams& params, std::uint64_t seed);

}  // namespace scout

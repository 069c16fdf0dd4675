#pragma once
// Hand-drawn beliefs: '?' unexplored (free in truth), '#' explored occupied,
// anything else explored free; rows top to bottom. Each explored cell is
// scanned on its own (a radius-0 footprint), so the mask is exactly the
// drawing. Marks such as 'A' are found with findMark (ascii_grid.hpp).

#include <initializer_list>
#include <string>
#include <vector>

#include "scout/world/belief.hpp"
#include "support/ascii_grid.hpp"

namespace scout::testing {

inline Belief asciiBelief(std::initializer_list<std::string> rows) {
  const OccupancyGrid truth = asciiGrid(rows);
  Belief belief(truth.width(), truth.height());
  const Footprint single(SensorModel{SensorShape::Square, 0, false});
  int y = 0;
  for (const std::string& row : rows) {
    for (int x = 0; x < truth.width(); ++x) {
      if (row[static_cast<std::size_t>(x)] != '?') belief.scan(truth, Cell{x, y}, single);
    }
    ++y;
  }
  return belief;
}

/// A 12 x 12 room (x, y in 1 .. 12) whose top edge (row 0, x = 1 .. 11: 11
/// cells, nearest (2, 0) at 8 cells from A), left edge (column 0, y = 3 .. 12:
/// 10 cells, nearest (0, 8) at 2) and a 2-cell gap in the bottom wall
/// (nearest (5, 13) at sqrt(34)) are unexplored; the agent A stands at (2, 8).
/// The frontier-cluster and explore_lite tests share it.
inline const std::initializer_list<std::string> kFrontierRoom = {
    "#???????????##",  //
    "#............#",  //
    "#............#",  //
    "?............#",  //
    "?............#",  //
    "?............#",  //
    "?............#",  //
    "?............#",  //
    "?.A..........#",  //
    "?............#",  //
    "?............#",  //
    "?............#",  //
    "?............#",  //
    "#####??#######",  //
};

}  // namespace scout::testing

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

}  // namespace scout::testing

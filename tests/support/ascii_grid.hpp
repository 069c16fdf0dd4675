#pragma once
// ASCII-art fixtures: '#' occupied, anything else free; rows top to bottom.
// Marks: 'S' and 'G' are free cells whose positions findMark() returns.

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include "scout/grid/grid.hpp"

namespace scout::testing {

inline OccupancyGrid asciiGrid(std::initializer_list<std::string> rows) {
  const std::vector<std::string> lines(rows);
  const int height = static_cast<int>(lines.size());
  const int width = height == 0 ? 0 : static_cast<int>(lines.front().size());
  OccupancyGrid grid(width, height, CellState::Free);
  for (int y = 0; y < height; ++y) {
    if (static_cast<int>(lines[static_cast<std::size_t>(y)].size()) != width) {
      throw std::invalid_argument("asciiGrid: ragged row " + std::to_string(y));
    }
    for (int x = 0; x < width; ++x) {
      if (lines[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] == '#') {
        grid(Cell{x, y}) = CellState::Occupied;
      }
    }
  }
  return grid;
}

inline Cell findMark(std::initializer_list<std::string> rows, char mark) {
  int y = 0;
  for (const std::string& row : rows) {
    const auto x = row.find(mark);
    if (x != std::string::npos) return Cell{static_cast<int>(x), y};
    ++y;
  }
  throw std::invalid_argument(std::string("findMark: no '") + mark + "'");
}

inline std::size_t countState(const OccupancyGrid& grid, CellState state) {
  std::size_t n = 0;
  for (CellState s : grid) n += s == state;
  return n;
}

}  // namespace scout::testing

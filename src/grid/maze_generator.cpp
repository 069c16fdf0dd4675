#include "scout/grid/maze_generator.hpp"

#include <array>
#include <vector>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"

namespace scout {

void MazeParams::validate() const {
  requireInRange("width", width, 3, 16384);
  requireInRange("height", height, 3, 16384);
  requireInRange("corridor_width", corridor_width, 1, 64);
  requireInRange("wall_thickness", wall_thickness, 1, 64);
  requireInRange("loop_fraction", loop_fraction, 0.0, 1.0);
  const int pitch = corridor_width + wall_thickness;
  if (width < pitch + wall_thickness || height < pitch + wall_thickness) {
    throw ParameterError("width x height", std::to_string(width) + " x " + std::to_string(height),
                         "at least corridor_width + 2 * wall_thickness = " +
                             std::to_string(pitch + wall_thickness) + " on each side");
  }
}

namespace {

// Carves the free rectangle [x0, x0 + w) x [y0, y0 + h).
void carve(OccupancyGrid& grid, int x0, int y0, int w, int h) {
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) grid(Cell{x, y}) = CellState::Free;
}

}  // namespace

OccupancyGrid generateMaze(const MazeParams& params, std::uint64_t seed) {
  params.validate();
  Rng rng(seed);
  const int pitch = params.corridor_width + params.wall_thickness;
  const int cols = (params.width - params.wall_thickness) / pitch;
  const int rows = (params.height - params.wall_thickness) / pitch;
  OccupancyGrid grid(params.width, params.height, CellState::Occupied);
  const auto origin = [&](int c, int r) {
    return Cell{params.wall_thickness + c * pitch, params.wall_thickness + r * pitch};
  };
  // Opens the wall between lattice cell (c, r) and its neighbour along (dc, dr).
  const auto open = [&](int c, int r, int dc, int dr) {
    const Cell o = origin(c, r);
    if (dc != 0) {
      const int x = dc > 0 ? o.x + params.corridor_width : o.x - params.wall_thickness;
      carve(grid, x, o.y, params.wall_thickness, params.corridor_width);
    } else {
      const int y = dr > 0 ? o.y + params.corridor_width : o.y - params.wall_thickness;
      carve(grid, o.x, y, params.corridor_width, params.wall_thickness);
    }
  };
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const Cell o = origin(c, r);
      carve(grid, o.x, o.y, params.corridor_width, params.corridor_width);
    }

  constexpr std::array<std::array<int, 2>, 4> kDirections{{{0, -1}, {-1, 0}, {1, 0}, {0, 1}}};
  std::vector<std::uint8_t> visited(static_cast<std::size_t>(cols * rows), 0);
  // Walls not opened by the backtracker, as (cell, direction) pairs with a
  // right or down direction only, so each wall appears once.
  std::vector<std::array<int, 3>> closed;
  std::vector<std::array<int, 2>> stack{{0, 0}};
  visited[0] = 1;
  while (!stack.empty()) {
    const auto [c, r] = stack.back();
    std::array<int, 4> choices{};
    int n = 0;
    for (int d = 0; d < 4; ++d) {
      const int nc = c + kDirections[d][0];
      const int nr = r + kDirections[d][1];
      if (nc < 0 || nr < 0 || nc >= cols || nr >= rows) continue;
      if (!visited[static_cast<std::size_t>(nr * cols + nc)]) choices[n++] = d;
    }
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    const int d = choices[rng.index(static_cast<std::size_t>(n))];
    const int nc = c + kDirections[d][0];
    const int nr = r + kDirections[d][1];
    open(c, r, kDirections[d][0], kDirections[d][1]);
    visited[static_cast<std::size_t>(nr * cols + nc)] = 1;
    stack.push_back({nc, nr});
  }
  if (params.loop_fraction > 0) {
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const Cell o = origin(c, r);
        if (c + 1 < cols && grid(Cell{o.x + params.corridor_width, o.y}) == CellState::Occupied)
          closed.push_back({c, r, 2});
        if (r + 1 < rows && grid(Cell{o.x, o.y + params.corridor_width}) == CellState::Occupied)
          closed.push_back({c, r, 3});
      }
    for (const auto& [c, r, d] : closed) {
      if (rng.uniform01() < params.loop_fraction) open(c, r, kDirections[d][0], kDirections[d][1]);
    }
  }
  return grid;
}

}  // namespace scout

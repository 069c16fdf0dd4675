#include "scout/grid/random_rectangles.hpp"

#include <algorithm>
#include <string>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"

namespace scout {

void RandomRectanglesParams::validate() const {
  requireInRange("width", width, 1, 16384);
  requireInRange("height", height, 1, 16384);
  requireInRange("density_min", density_min, 0.0, 0.9);
  requireInRange("density_max", density_max, density_min, 0.9);
  requireInRange("max_obstacle_size", max_obstacle_size, 1, 4096);
}

OccupancyGrid generateRandomRectangles(const RandomRectanglesParams& params, std::uint64_t seed) {
  params.validate();
  Rng rng(seed);
  OccupancyGrid grid(params.width, params.height, CellState::Free);
  const double density = params.density_min == params.density_max
                             ? params.density_min
                             : rng.uniformReal(params.density_min, params.density_max);
  const auto target = static_cast<std::size_t>(density * static_cast<double>(grid.size()));
  const int max_h = std::min(params.max_obstacle_size, params.height);
  const int max_w = std::min(params.max_obstacle_size, params.width);
  std::size_t occupied = 0;
  while (occupied < target) {
    const auto h = static_cast<int>(rng.uniformInt(1, max_h));
    const auto w = static_cast<int>(rng.uniformInt(1, max_w));
    const auto x0 = static_cast<int>(rng.uniformInt(0, params.width - w));
    const auto y0 = static_cast<int>(rng.uniformInt(0, params.height - h));
    for (int y = y0; y < y0 + h; ++y) {
      for (int x = x0; x < x0 + w; ++x) {
        CellState& cell = grid(Cell{x, y});
        if (cell == CellState::Free) {
          cell = CellState::Occupied;
          ++occupied;
        }
      }
    }
  }
  return grid;
}

}  // namespace scout

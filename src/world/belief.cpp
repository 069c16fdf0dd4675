#include "scout/world/belief.hpp"

namespace scout {

Belief::Belief(int width, int height)
    : mask_(width, height, 0), map_(width, height, CellState::Unknown) {}

std::size_t predictScan(Mask& mask, const Grid<CellState>& known, Cell at,
                        const Footprint& footprint) {
  std::size_t fresh = 0;
  const auto blocked = [&known](Cell c) { return known(c) == CellState::Occupied; };
  footprint.forEachVisible(mask.width(), mask.height(), at, blocked, [&](Cell c) {
    std::uint8_t& m = mask(c);
    fresh += m == 0;
    m = 1;
  });
  return fresh;
}

}  // namespace scout

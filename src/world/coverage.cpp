#include "scout/world/coverage.hpp"

#include <cstddef>
#include <cstdint>

#include "scout/grid/components.hpp"
#include "scout/grid/motion.hpp"

namespace scout {

CoverageTarget coverageTarget(const OccupancyGrid& truth, Cell start, Connectivity connectivity,
                              std::size_t done_unexplored) {
  CoverageTarget target;
  target.done_unexplored = done_unexplored;
  target.reachable = reachableFrom(truth, start, connectivity);
  target.coverable = target.reachable;
  const int w = truth.width();
  const int h = truth.height();
  const auto stride = static_cast<std::ptrdiff_t>(w);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!target.reachable[i]) continue;
    ++target.reachable_count;
    const Cell cell = truth.cell(i);
    if (cell.x > 0 && cell.y > 0 && cell.x + 1 < w && cell.y + 1 < h) {
      // Inside the border: the 3 x 3 block by index, no bounds tests.
      std::uint8_t* centre = target.coverable.data() + i;
      for (const std::ptrdiff_t row : {-stride, std::ptrdiff_t{0}, stride}) {
        centre[row - 1] = centre[row] = centre[row + 1] = 1;
      }
      continue;
    }
    for (const Cell offset : kNeighbourOffsets) {
      const Cell n = cell + offset;
      if (truth.contains(n)) target.coverable(n) = 1;
    }
  }
  for (std::size_t i = 0; i < truth.size(); ++i) {
    target.coverable_count += target.coverable[i];
    target.coverable_free_count += target.coverable[i] & (truth[i] == CellState::Free);
  }
  return target;
}

std::size_t coveredCount(const Mask& explored, const CoverageTarget& target) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < explored.size(); ++i) {
    count += (explored[i] & target.coverable[i]) != 0;
  }
  return count;
}

}  // namespace scout

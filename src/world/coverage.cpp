#include "scout/world/coverage.hpp"

#include "scout/grid/components.hpp"
#include "scout/grid/motion.hpp"

namespace scout {

CoverageTarget coverageTarget(const OccupancyGrid& truth, Cell start, Connectivity connectivity) {
  CoverageTarget target;
  target.reachable = reachableFrom(truth, start, connectivity);
  target.coverable = target.reachable;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!target.reachable[i]) continue;
    ++target.reachable_count;
    const Cell cell = truth.cell(i);
    for (const Cell offset : kNeighbourOffsets) {
      const Cell n = cell + offset;
      if (truth.contains(n)) target.coverable(n) = 1;
    }
  }
  for (const std::uint8_t c : target.coverable) target.coverable_count += c;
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

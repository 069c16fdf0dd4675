#include "scout/grid/start_cell.hpp"

#include "scout/core/random.hpp"
#include "scout/grid/components.hpp"

namespace scout {

std::optional<Cell> drawStartCell(const OccupancyGrid& truth, std::uint64_t seed) {
  const Components components = freeComponents(truth, Connectivity::Four);
  const std::int32_t largest = components.largest();
  if (largest < 0) return std::nullopt;
  Rng rng(seed);
  std::size_t pick = rng.index(components.sizes[static_cast<std::size_t>(largest)]);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (components.label[i] != largest) continue;
    if (pick == 0) return truth.cell(i);
    --pick;
  }
  return std::nullopt;  // unreachable: the component has that many cells
}

}  // namespace scout

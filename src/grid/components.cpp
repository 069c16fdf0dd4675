#include "scout/grid/components.hpp"

#include "scout/grid/motion.hpp"

namespace scout {
namespace {

// Breadth-first flood fill from `seed`, writing `id` into `label` (which must hold
// `unvisited` for cells not yet reached). Returns the number of cells filled.
std::size_t flood(const OccupancyGrid& truth, Cell seed, Connectivity connectivity,
                  Grid<std::int32_t>& label, std::int32_t id, std::vector<std::size_t>& queue) {
  const auto passable = [&truth](Cell c) {
    return truth.contains(c) && truth(c) == CellState::Free;
  };
  const int neighbours = neighbourCount(connectivity);
  queue.clear();
  queue.push_back(truth.index(seed));
  label[truth.index(seed)] = id;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell cell = truth.cell(queue[head]);
    for (int k = 0; k < neighbours; ++k) {
      const Cell offset = kNeighbourOffsets[static_cast<std::size_t>(k)];
      if (!canStep(passable, cell, offset)) continue;
      const std::size_t next = truth.index(cell + offset);
      if (label[next] != -2) continue;
      label[next] = id;
      queue.push_back(next);
    }
  }
  return queue.size();
}

}  // namespace

std::int32_t Components::largest() const noexcept {
  std::int32_t best = -1;
  for (std::size_t id = 0; id < sizes.size(); ++id) {
    if (best < 0 || sizes[id] > sizes[static_cast<std::size_t>(best)]) {
      best = static_cast<std::int32_t>(id);
    }
  }
  return best;
}

Components freeComponents(const OccupancyGrid& truth, Connectivity connectivity) {
  Components result;
  // -2 marks free cells not yet labelled, -1 blocked cells.
  result.label = Grid<std::int32_t>(truth.width(), truth.height(), -1);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] == CellState::Free) result.label[i] = -2;
  }
  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (result.label[i] != -2) continue;
    const auto id = static_cast<std::int32_t>(result.sizes.size());
    result.sizes.push_back(flood(truth, truth.cell(i), connectivity, result.label, id, queue));
  }
  return result;
}

Mask reachableFrom(const OccupancyGrid& truth, Cell start, Connectivity connectivity) {
  Mask reachable(truth.width(), truth.height(), 0);
  if (!truth.contains(start) || truth(start) != CellState::Free) return reachable;
  Grid<std::int32_t> label(truth.width(), truth.height(), -1);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] == CellState::Free) label[i] = -2;
  }
  std::vector<std::size_t> queue;
  flood(truth, start, connectivity, label, 0, queue);
  for (std::size_t index : queue) reachable[index] = 1;
  return reachable;
}

}  // namespace scout

#include "scout/optimum/coverage_problem.hpp"

#include <algorithm>

#include "scout/episode/episode_start.hpp"
#include "scout/grid/motion.hpp"

namespace scout::optimum {

int headingSlot(Cell step) noexcept {
  if (step.x == 0 && step.y == 0) return kInitialHeadingSlot;
  for (int i = 0; i < kHeadings; ++i) {
    if (kNeighbourOffsets[static_cast<std::size_t>(i)] == step) return i;
  }
  return kInitialHeadingSlot;
}

CoverageProblem::CoverageProblem(const OccupancyGrid& truth, Cell start, const SensorModel& sensor,
                                 Connectivity connectivity, std::size_t done_unexplored)
    : truth_(&truth),
      start_(start),
      footprint_((sensor.validate(connectivity), sensor)),
      connectivity_(connectivity),
      vertex_id_(truth.width(), truth.height(), -1) {
  checkEpisodeStart(truth, start);
  target_ = coverageTarget(truth, start, connectivity, done_unexplored);
  Grid<std::int32_t> target_id(truth.width(), truth.height(), -1);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const Cell c = truth.cell(i);
    if (target_.reachable[i]) {
      vertex_id_[i] = static_cast<std::int32_t>(vertex_cells_.size());
      vertex_cells_.push_back(c);
    }
    if (target_.coverable[i]) {
      target_id[i] = static_cast<std::int32_t>(target_cells_.size());
      target_cells_.push_back(c);
      target_free_.push_back(truth[i] == CellState::Free ? 1 : 0);
    }
  }
  start_vertex_ = static_cast<std::uint32_t>(vertex_id_(start));

  const std::size_t n = vertex_cells_.size();
  const auto passable = [&truth](Cell c) {
    return truth.contains(c) && truth(c) == CellState::Free;
  };
  move_begin_.reserve(n + 1);
  for (std::size_t v = 0; v < n; ++v) {
    move_begin_.push_back(moves_.size());
    for (int k = 0; k < neighbourCount(connectivity); ++k) {
      const Cell offset = kNeighbourOffsets[static_cast<std::size_t>(k)];
      if (!canStep(passable, vertex_cells_[v], offset)) continue;
      moves_.push_back({static_cast<std::uint32_t>(vertex_id_(vertex_cells_[v] + offset)),
                        static_cast<std::uint8_t>(k)});
    }
  }
  move_begin_.push_back(moves_.size());

  heading_dependent_ = sensor.shape == SensorShape::Laser;
  const auto blocked = [&truth](Cell c) { return truth(c) == CellState::Occupied; };
  std::vector<std::uint32_t> scan;
  const auto scanAt = [&](std::size_t v, int slot) {
    scan.clear();
    footprint_.forEachVisible(truth.width(), truth.height(), vertex_cells_[v],
                              kNeighbourOffsets[static_cast<std::size_t>(slot)], blocked,
                              [&](Cell c) {
                                const std::int32_t t = target_id(c);
                                if (t >= 0) scan.push_back(static_cast<std::uint32_t>(t));
                              });
    // The laser may visit a cell once per beam.
    std::sort(scan.begin(), scan.end());
    scan.erase(std::unique(scan.begin(), scan.end()), scan.end());
  };
  const auto push = [this](const std::vector<std::uint32_t>& cells) {
    seen_begin_.push_back(seen_cells_.size());
    seen_cells_.insert(seen_cells_.end(), cells.begin(), cells.end());
  };
  if (!heading_dependent_) {
    for (std::size_t v = 0; v < n; ++v) {
      scanAt(v, kInitialHeadingSlot);
      push(scan);
    }
  } else {
    std::vector<std::vector<std::uint32_t>> any(n), always(n);
    std::vector<std::uint32_t> merged;
    for (int slot = 0; slot < kHeadings; ++slot) {
      for (std::size_t v = 0; v < n; ++v) {
        scanAt(v, slot);
        push(scan);
        if (slot == 0) {
          any[v] = scan;
          always[v] = scan;
          continue;
        }
        merged.clear();
        std::set_union(any[v].begin(), any[v].end(), scan.begin(), scan.end(),
                       std::back_inserter(merged));
        any[v].swap(merged);
        merged.clear();
        std::set_intersection(always[v].begin(), always[v].end(), scan.begin(), scan.end(),
                              std::back_inserter(merged));
        always[v].swap(merged);
      }
    }
    for (std::size_t v = 0; v < n; ++v) push(any[v]);
    for (std::size_t v = 0; v < n; ++v) push(always[v]);
  }
  seen_begin_.push_back(seen_cells_.size());

  // Feasible when the targets no vertex sees can be left unexplored.
  std::vector<std::uint8_t> seeable(target_cells_.size(), 0);
  for (std::size_t v = 0; v < n; ++v) {
    for (const std::uint32_t t : seenAny(v)) seeable[t] = 1;
  }
  std::size_t unseeable = 0;
  std::size_t unseeable_free = 0;
  for (std::size_t t = 0; t < seeable.size(); ++t) {
    unseeable += seeable[t] == 0;
    unseeable_free += seeable[t] == 0 && target_free_[t] != 0;
  }
  feasible_ = done(targetCount() - unseeable, freeTargetCount() - unseeable_free);
}

std::span<const std::uint32_t> CoverageProblem::seen(std::size_t v, int h) const noexcept {
  const std::size_t block =
      heading_dependent_ ? static_cast<std::size_t>(h) * vertexCount() + v : v;
  return {seen_cells_.data() + seen_begin_[block], seen_cells_.data() + seen_begin_[block + 1]};
}

std::span<const std::uint32_t> CoverageProblem::seenAny(std::size_t v) const noexcept {
  const std::size_t block = heading_dependent_ ? kHeadings * vertexCount() + v : v;
  return {seen_cells_.data() + seen_begin_[block], seen_cells_.data() + seen_begin_[block + 1]};
}

std::span<const std::uint32_t> CoverageProblem::seenAlways(std::size_t v) const noexcept {
  const std::size_t block = heading_dependent_ ? (kHeadings + 1) * vertexCount() + v : v;
  return {seen_cells_.data() + seen_begin_[block], seen_cells_.data() + seen_begin_[block + 1]};
}

std::vector<std::int32_t> CoverageProblem::stepDistances(
    std::span<const std::uint32_t> sources) const {
  std::vector<std::int32_t> dist(vertexCount(), -1);
  std::vector<std::uint32_t> queue;
  queue.reserve(vertexCount());
  for (const std::uint32_t s : sources) {
    if (dist[s] != 0) {
      dist[s] = 0;
      queue.push_back(s);
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t v = queue[head];
    for (const Move m : moves(v)) {
      if (dist[m.to] >= 0) continue;
      dist[m.to] = dist[v] + 1;
      queue.push_back(m.to);
    }
  }
  return dist;
}

void CoverageProblem::appendShortestPath(std::uint32_t from, std::span<const std::int32_t> to_goal,
                                         std::vector<std::uint32_t>& out) const {
  if (to_goal[from] < 0) return;
  std::uint32_t at = from;
  while (to_goal[at] > 0) {
    for (const Move m : moves(at)) {
      if (to_goal[m.to] == to_goal[at] - 1) {
        at = m.to;
        break;
      }
    }
    out.push_back(at);
  }
}

}  // namespace scout::optimum

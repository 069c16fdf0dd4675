#pragma once
/// The agent's belief: the mask of explored cells and the map it has seen.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "scout/grid/grid.hpp"
#include "scout/world/sensor.hpp"

namespace scout {

class Belief {
 public:
  Belief() = default;
  Belief(int width, int height);
  /// A copy gets an identity of its own: its history may diverge from the original's.
  Belief(const Belief& other);
  Belief& operator=(const Belief& other);
  Belief(Belief&&) noexcept = default;
  Belief& operator=(Belief&&) noexcept = default;
  ~Belief() = default;

  [[nodiscard]] int width() const noexcept { return mask_.width(); }
  [[nodiscard]] int height() const noexcept { return mask_.height(); }
  /// 1 where explored (the paper's mask).
  [[nodiscard]] const Mask& mask() const noexcept { return mask_; }
  /// Known states: Unknown exactly where the mask is 0.
  [[nodiscard]] const Grid<CellState>& map() const noexcept { return map_; }
  [[nodiscard]] std::size_t exploredCount() const noexcept { return explored_count_; }
  [[nodiscard]] bool explored(Cell c) const noexcept { return mask_(c) != 0; }
  [[nodiscard]] bool knownOccupied(Cell c) const noexcept { return map_(c) == CellState::Occupied; }
  /// Row-major indices of explored cells in the order they were explored. With
  /// identity(), lets a consumer bring derived state (frontier, passability) up
  /// to date from what changed since it last looked, instead of rescanning.
  [[nodiscard]] const std::vector<std::uint32_t>& exploredLog() const noexcept { return log_; }
  /// Unique per belief object (and per copy); 0 for a default-constructed one.
  [[nodiscard]] std::uint64_t identity() const noexcept { return identity_; }

  /// Scans the truth from `agent` heading along `heading` (the direction of the
  /// last step; see Footprint::forEachVisible): every visible cell becomes
  /// explored and its true state is copied. Calls on_new(cell) for each newly
  /// explored cell and returns how many there were.
  template <typename OnNew>
  std::size_t scan(const OccupancyGrid& truth, Cell agent, Cell heading, const Footprint& footprint,
                   const OnNew& on_new) {
    std::size_t fresh = 0;
    const auto blocked = [&truth](Cell c) { return truth(c) == CellState::Occupied; };
    footprint.forEachVisible(
        width(), height(), agent, heading, blocked,
        [&](Cell c) {
          const std::size_t i = mask_.index(c);
          mask_[i] = 1;
          map_[i] = truth[i];
          log_.push_back(static_cast<std::uint32_t>(i));
          ++fresh;
          on_new(c);
        },
        [this](Cell c) { return mask_(c) != 0; });
    explored_count_ += fresh;
    return fresh;
  }
  std::size_t scan(const OccupancyGrid& truth, Cell agent, Cell heading,
                   const Footprint& footprint) {
    return scan(truth, agent, heading, footprint, [](Cell) {});
  }
  /// scan() for a square footprint without occlusion (`radius` r) after a
  /// unit step along `step` onto `agent`, when the whole square around the
  /// previous cell is explored: only the step's leading edge (a row and/or a
  /// column of the square) can hold new cells, so only it is looked at. The
  /// same cells, in the same order (row-major), as scan() finds.
  template <typename OnNew>
  std::size_t scanSquareEdge(const OccupancyGrid& truth, Cell agent, Cell step, int radius,
                             const OnNew& on_new) {
    std::size_t fresh = 0;
    const auto look = [&](int x, int y) {
      if (x < 0 || x >= width()) return;
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width()) +
                            static_cast<std::size_t>(x);
      if (mask_[i] != 0) return;
      mask_[i] = 1;
      map_[i] = truth[i];
      log_.push_back(static_cast<std::uint32_t>(i));
      ++fresh;
      on_new(Cell{x, y});
    };
    const int edge_row = agent.y + step.y * radius;
    const int edge_column = agent.x + step.x * radius;
    for (int y = std::max(agent.y - radius, 0); y <= std::min(agent.y + radius, height() - 1);
         ++y) {
      if (step.y != 0 && y == edge_row) {
        for (int x = agent.x - radius; x <= agent.x + radius; ++x) look(x, y);
      } else if (step.x != 0) {
        look(edge_column, y);
      }
    }
    explored_count_ += fresh;
    return fresh;
  }
  /// A scan with kInitialHeading (the first scan of an episode).
  std::size_t scan(const OccupancyGrid& truth, Cell agent, const Footprint& footprint) {
    return scan(truth, agent, kInitialHeading, footprint, [](Cell) {});
  }
  template <typename OnNew>
  std::size_t scan(const OccupancyGrid& truth, Cell agent, const Footprint& footprint,
                   const OnNew& on_new) {
    return scan(truth, agent, kInitialHeading, footprint, on_new);
  }

 private:
  static std::uint64_t nextIdentity() noexcept;

  Mask mask_;
  Grid<CellState> map_;
  std::size_t explored_count_ = 0;
  std::vector<std::uint32_t> log_;
  std::uint64_t identity_ = 0;
};

/// The scan the agent expects at `at` heading along `heading`, applied to a
/// copy of the mask (temp_mask): with occlusion (and for the laser), rays are
/// stopped by cells the belief knows to be occupied (unknown counts as free).
/// Returns the number of cells newly set in `mask`.
std::size_t predictScan(Mask& mask, const Grid<CellState>& known, Cell at, Cell heading,
                        const Footprint& footprint);

}  // namespace scout

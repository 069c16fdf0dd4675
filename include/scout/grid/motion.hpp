#pragma once
/// The motion model: one step moves to a 4- or 8-neighbour; a diagonal step is
/// allowed only when both side cells are passable (no corner cutting).

#include <array>
#include <cmath>

#include "scout/grid/cell.hpp"

namespace scout {

/// Cardinal offsets in the project's fixed neighbour order: up, left, right, down.
inline constexpr std::array<Cell, 4> kCardinalOffsets{{{0, -1}, {-1, 0}, {1, 0}, {0, 1}}};
/// Diagonal offsets in fixed order: up-left, up-right, down-left, down-right.
inline constexpr std::array<Cell, 4> kDiagonalOffsets{{{-1, -1}, {1, -1}, {-1, 1}, {1, 1}}};
/// All eight offsets: the four cardinals first, then the diagonals.
inline constexpr std::array<Cell, 8> kNeighbourOffsets{
    {{0, -1}, {-1, 0}, {1, 0}, {0, 1}, {-1, -1}, {1, -1}, {-1, 1}, {1, 1}}};

/// Number of offsets of kNeighbourOffsets used by a connectivity.
constexpr int neighbourCount(Connectivity connectivity) noexcept {
  return connectivity == Connectivity::Four ? 4 : 8;
}

inline constexpr double kSqrt2 = 1.41421356237309504880;

/// Cost of one step along an offset of kNeighbourOffsets [cells].
constexpr double stepCost(Cell offset) noexcept {
  return (offset.x != 0 && offset.y != 0) ? kSqrt2 : 1.0;
}

/// True when a step from `from` along `offset` is legal: the target is passable
/// and, for a diagonal, both side cells are passable too. `passable(Cell)` must
/// return false outside the grid.
template <typename Passable>
bool canStep(const Passable& passable, Cell from, Cell offset) {
  const Cell to = from + offset;
  if (!passable(to)) return false;
  if (offset.x != 0 && offset.y != 0) {
    return passable(Cell{from.x + offset.x, from.y}) && passable(Cell{from.x, from.y + offset.y});
  }
  return true;
}

/// Lower bound on path length between two cells: Manhattan for 4-connected,
/// octile for 8-connected [cells].
inline double distanceHeuristic(Connectivity connectivity, Cell a, Cell b) noexcept {
  const int dx = std::abs(a.x - b.x);
  const int dy = std::abs(a.y - b.y);
  if (connectivity == Connectivity::Four) return static_cast<double>(dx + dy);
  const int lo = dx < dy ? dx : dy;
  const int hi = dx < dy ? dy : dx;
  return static_cast<double>(hi - lo) + kSqrt2 * static_cast<double>(lo);
}

}  // namespace scout

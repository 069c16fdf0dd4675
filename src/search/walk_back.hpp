#pragma once
// The walk-back shared by AStar and MultiGoalSearch. Both must return the same
// path for the same distances, so the rule lives in one place (see astar.hpp).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scout/core/error.hpp"
#include "scout/grid/motion.hpp"
#include "scout/search/path.hpp"

namespace scout::search::detail {

/// Tolerance on octile lengths [cells]. Distinct octile lengths a + b sqrt(2) on
/// grids up to ~10^6 steps differ by more than 1e-7, and rounding along a path
/// stays far below 1e-9, so comparisons within this tolerance are exact.
inline constexpr double kLengthEpsilon = 1e-9;

/// The octile predecessor rule: whether a cell at distance `from` lies one
/// step along kNeighbourOffsets[k] short of a cell at distance `to`.
inline bool octileStepBefore(double from, int k, double to) {
  return std::abs(from + stepCost(kNeighbourOffsets[static_cast<std::size_t>(k)]) - to) <=
         kLengthEpsilon;
}

/// Appends the path from `start` (excluded) to `goal` (included) to `out`.
/// `is_predecessor(n, cur, k)` says whether the neighbour n = cur +
/// kNeighbourOffsets[k] (indices into `passable`) is settled and its distance
/// plus the step cost equals cur's. Bounds and the legality of the step (no
/// corner cutting) are checked here, before it is called.
template <typename IsPredecessor>
void walkBack(const PassabilityGrid& passable, Connectivity connectivity, Cell start, Cell goal,
              std::vector<Cell>& out, IsPredecessor&& is_predecessor) {
  const auto passable_at = [&passable](Cell c) { return passable.contains(c) && passable(c) != 0; };
  const int count = neighbourCount(connectivity);
  const std::size_t first = out.size();
  Cell current = goal;
  while (!(current == start)) {
    out.push_back(current);
    const std::size_t current_index = passable.index(current);
    bool stepped = false;
    for (int k = 0; k < count; ++k) {
      const Cell offset = kNeighbourOffsets[static_cast<std::size_t>(k)];
      const Cell next = current + offset;
      if (!passable.contains(next)) continue;
      // A step is legal in both directions or in neither: same target cells and
      // the same two side cells.
      if (!canStep(passable_at, current, offset)) continue;
      if (is_predecessor(passable.index(next), current_index, k)) {
        current = next;
        stepped = true;
        break;
      }
    }
    if (!stepped) {
      // Unreachable when the distances are exact: every settled cell but the
      // start has a settled predecessor.
      throw Error("search: no predecessor while walking back from " + std::to_string(goal.x) +
                  ", " + std::to_string(goal.y));
    }
  }
  std::reverse(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

}  // namespace scout::search::detail

#pragma once
/// Search results shared by A* and the multi-goal search.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "scout/grid/cell.hpp"
#include "scout/grid/grid.hpp"

namespace scout::search {

/// Expected outcomes of a search (misuse, such as mismatched grid sizes, throws).
enum class SearchStatus : std::uint8_t {
  Found,         ///< path holds a shortest path
  NoPath,        ///< goal not reachable from start
  StartBlocked,  ///< start outside the grid or not passable
  GoalBlocked,   ///< goal outside the grid or not passable
};

const char* toString(SearchStatus status) noexcept;

/// One path: the cells after the start up to and including the goal (empty when
/// start == goal), and its length [cells] (steps for 4-connected; octile length,
/// diagonal sqrt(2), for 8-connected).
struct PathResult {
  SearchStatus status = SearchStatus::NoPath;
  std::vector<Cell> path;
  double length = 0.0;
  [[nodiscard]] bool found() const noexcept { return status == SearchStatus::Found; }
};

/// Length of a path that starts next to `from` [cells]: cardinal steps plus
/// sqrt(2) per diagonal step, summed in this one way, so that every caller gets
/// bit-identical lengths for equal paths (a search's running sums may round
/// differently).
double pathLength(Cell from, const std::vector<Cell>& path) noexcept;

/// What the search may pass through: 1 = passable. Built from a truth map or from
/// the agent's belief with an unknown-cell policy (see passability.hpp).
using PassabilityGrid = Grid<std::uint8_t>;

/// Options common to every search.
struct SearchOptions {
  Connectivity connectivity = Connectivity::Four;
};

}  // namespace scout::search

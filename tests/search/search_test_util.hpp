#pragma once
// Fixtures and checks shared by the search tests: ASCII-art grids, seeded random
// grids, a path checker, and a plain reference search (full Dijkstra, then the
// documented walk-back rule) that the fast searches are compared with.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <queue>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scout/grid/motion.hpp"
#include "scout/search/path.hpp"

namespace scout::search::test {

/// A grid drawn as text: '#' blocked, anything else passable; 'S' and 'G' mark
/// the start and goal when present.
struct AsciiGrid {
  PassabilityGrid passable;
  Cell start;
  Cell goal;
};

inline AsciiGrid fromAscii(std::initializer_list<std::string_view> rows) {
  AsciiGrid out;
  const int height = static_cast<int>(rows.size());
  const int width = height == 0 ? 0 : static_cast<int>(rows.begin()->size());
  out.passable = PassabilityGrid(width, height, 0);
  int y = 0;
  for (const std::string_view row : rows) {
    EXPECT_EQ(static_cast<int>(row.size()), width) << "ragged ASCII grid, row " << y;
    for (int x = 0; x < width && x < static_cast<int>(row.size()); ++x) {
      const char c = row[static_cast<std::size_t>(x)];
      out.passable(Cell{x, y}) = c == '#' ? 0 : 1;
      if (c == 'S') out.start = {x, y};
      if (c == 'G') out.goal = {x, y};
    }
    ++y;
  }
  return out;
}

/// Uniform real in [0, 1) from the top 53 bits, identical on every platform
/// (unlike the standard distributions).
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Integer in [0, n); the modulo bias is irrelevant for test fixtures.
inline int uniformIndex(std::mt19937_64& rng, int n) {
  return static_cast<int>(rng() % static_cast<std::uint64_t>(n));
}

/// Each cell blocked with probability `blocked_fraction`.
inline PassabilityGrid randomGrid(std::mt19937_64& rng, int width, int height,
                                  double blocked_fraction) {
  PassabilityGrid grid(width, height, 1);
  for (auto& cell : grid) cell = uniform01(rng) < blocked_fraction ? 0 : 1;
  return grid;
}

/// Open space with `count` random blocked rectangles of sides 1..max_side: large
/// open areas, where many shortest paths tie.
inline PassabilityGrid randomRectangleGrid(std::mt19937_64& rng, int width, int height, int count,
                                           int max_side) {
  PassabilityGrid grid(width, height, 1);
  for (int r = 0; r < count; ++r) {
    const int w = 1 + uniformIndex(rng, max_side);
    const int h = 1 + uniformIndex(rng, max_side);
    const int x0 = uniformIndex(rng, width);
    const int y0 = uniformIndex(rng, height);
    for (int y = y0; y < y0 + h && y < height; ++y) {
      for (int x = x0; x < x0 + w && x < width; ++x) grid(Cell{x, y}) = 0;
    }
  }
  return grid;
}

inline Cell randomCell(std::mt19937_64& rng, const PassabilityGrid& grid) {
  return {uniformIndex(rng, grid.width()), uniformIndex(rng, grid.height())};
}

inline bool passableAt(const PassabilityGrid& grid, Cell c) {
  return grid.contains(c) && grid(c) != 0;
}

/// Checks that `path` leads from `start` (excluded) to `goal` by legal steps
/// (no corner cutting) through passable cells and has the given length.
inline ::testing::AssertionResult isValidPath(const PassabilityGrid& grid,
                                              Connectivity connectivity, Cell start, Cell goal,
                                              const std::vector<Cell>& path, double length) {
  const auto passable = [&grid](Cell c) { return passableAt(grid, c); };
  Cell at = start;
  double total = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Cell step = path[i] - at;
    const bool cardinal = std::abs(step.x) + std::abs(step.y) == 1;
    const bool diagonal = std::abs(step.x) == 1 && std::abs(step.y) == 1;
    if (!cardinal && !(diagonal && connectivity == Connectivity::Eight)) {
      return ::testing::AssertionFailure()
             << "step " << i << " from " << at << " to " << path[i] << " is not a neighbour step";
    }
    if (!canStep(passable, at, step)) {
      return ::testing::AssertionFailure()
             << "step " << i << " from " << at << " to " << path[i] << " is not legal";
    }
    total += stepCost(step);
    at = path[i];
  }
  if (!(at == goal)) {
    return ::testing::AssertionFailure() << "path ends at " << at << ", not at goal " << goal;
  }
  if (std::abs(total - length) > 1e-9) {
    return ::testing::AssertionFailure()
           << "path length " << total << " but reported length " << length;
  }
  return ::testing::AssertionSuccess();
}

/// The obviously correct reference: Dijkstra over the whole component of the
/// start with std::priority_queue, then the walk-back rule of astar.hpp, written
/// out again independently of the library.
class ReferenceSearch {
 public:
  ReferenceSearch(const PassabilityGrid& grid, Connectivity connectivity, Cell start)
      : grid_(grid), connectivity_(connectivity), start_(start) {
    dist_.assign(grid.size(), std::numeric_limits<double>::infinity());
    if (!passableAt(grid, start)) return;
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    dist_[grid.index(start)] = 0.0;
    open.push({0.0, grid.index(start)});
    const auto passable = [&grid](Cell c) { return passableAt(grid, c); };
    while (!open.empty()) {
      const auto [d, index] = open.top();
      open.pop();
      if (d > dist_[index]) continue;
      const Cell cell = grid.cell(index);
      for (int k = 0; k < neighbourCount(connectivity); ++k) {
        const Cell offset = kNeighbourOffsets[static_cast<std::size_t>(k)];
        if (!canStep(passable, cell, offset)) continue;
        const std::size_t next = grid.index(cell + offset);
        const double nd = d + stepCost(offset);
        if (nd < dist_[next] - 1e-12) {
          dist_[next] = nd;
          open.push({nd, next});
        }
      }
    }
  }

  /// Distance from the start, infinity when unreachable [cells].
  [[nodiscard]] double distance(Cell c) const { return dist_[grid_.index(c)]; }

  /// The documented path to a reachable goal.
  [[nodiscard]] std::vector<Cell> path(Cell goal) const {
    const auto passable = [this](Cell c) { return passableAt(grid_, c); };
    std::vector<Cell> reversed;
    Cell at = goal;
    while (!(at == start_)) {
      reversed.push_back(at);
      bool moved = false;
      for (int k = 0; k < neighbourCount(connectivity_) && !moved; ++k) {
        const Cell offset = kNeighbourOffsets[static_cast<std::size_t>(k)];
        const Cell next = at + offset;
        if (!passableAt(grid_, next) || !canStep(passable, next, at - next)) continue;
        if (std::abs(distance(next) + stepCost(offset) - distance(at)) <= 1e-9) {
          at = next;
          moved = true;
        }
      }
      if (!moved) {
        ADD_FAILURE() << "reference walk back stuck at " << at;
        return {};
      }
    }
    return {reversed.rbegin(), reversed.rend()};
  }

 private:
  const PassabilityGrid& grid_;
  Connectivity connectivity_;
  Cell start_;
  std::vector<double> dist_;
};

}  // namespace scout::search::test

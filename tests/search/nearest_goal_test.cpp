// NearestGoalSearch (nearest_goal.hpp): the nearest goals, their distances and
// paths against MultiGoalSearch's on hand-drawn and random grids, and that it
// settles only the nearest layer.
#include "scout/search/nearest_goal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "scout/core/error.hpp"
#include "scout/search/multi_goal.hpp"
#include "search_test_util.hpp"

namespace scout::search {
namespace {

using test::fromAscii;

constexpr SearchOptions kFour{Connectivity::Four};
constexpr SearchOptions kEight{Connectivity::Eight};

bool lessRowMajor(Cell p, Cell q) { return p.y != q.y ? p.y < q.y : p.x < q.x; }

std::vector<Cell> sortedCells(std::vector<Cell> cells) {
  std::sort(cells.begin(), cells.end(), lessRowMajor);
  return cells;
}

TEST(NearestGoalSearchTest, FindsEveryGoalOfTheNearestLayerOnly) {
  const auto map = fromAscii({
      "......",
      "..S...",
      "......",
      "......",
      ".....G",
  });
  // (0, 1) and (4, 1) are 2 steps away (4-connected), (2, 3) too; (5, 4) is 6.
  const std::vector<Cell> goals{map.goal, {0, 1}, {4, 1}, {2, 3}, {0, 1}};
  NearestGoalSearch search(kFour);
  const std::size_t expanded = search.run(map.passable, map.start, goals);
  EXPECT_EQ(expanded, search.expansions());
  EXPECT_EQ(sortedCells(search.nearest()), (std::vector<Cell>{{0, 1}, {4, 1}, {2, 3}}));
  EXPECT_EQ(search.distance({0, 1}), 2.0);
  EXPECT_LT(search.distance(map.goal), 0.0);  // farther than the nearest layer: not settled
  std::vector<Cell> path;
  search.appendPath({4, 1}, path);
  EXPECT_EQ(path, (std::vector<Cell>{{3, 1}, {4, 1}}));
  EXPECT_THROW(search.appendPath(map.goal, path), Error);

  // 8-connected: (4, 1) and (2, 3) are 2 away, (0, 1) too; the diagonal (3, 2) is sqrt 2.
  NearestGoalSearch eight(kEight);
  eight.run(map.passable, map.start, std::vector<Cell>{{0, 1}, {3, 2}, {4, 1}});
  EXPECT_EQ(eight.nearest(), (std::vector<Cell>{{3, 2}}));
  EXPECT_DOUBLE_EQ(eight.distance({3, 2}), kSqrt2);
}

TEST(NearestGoalSearchTest, StartGoalBlockedAndUnreachableGoals) {
  const auto map = fromAscii({
      "S.#..",
      "..#.G",
      "..#..",
  });
  for (const SearchOptions options : {kFour, kEight}) {
    NearestGoalSearch search(options);
    // The start itself is the nearest goal, at 0, with an empty path.
    search.run(map.passable, map.start, std::vector<Cell>{{1, 1}, map.start});
    EXPECT_EQ(search.nearest(), (std::vector<Cell>{map.start}));
    EXPECT_EQ(search.distance(map.start), 0.0);
    std::vector<Cell> path;
    search.appendPath(map.start, path);
    EXPECT_TRUE(path.empty());
    // Behind the wall, blocked, or outside the grid: none found.
    search.run(map.passable, map.start, std::vector<Cell>{map.goal, {2, 0}, {-1, 0}, {9, 9}});
    EXPECT_TRUE(search.nearest().empty());
    // A blocked start finds nothing.
    search.run(map.passable, {2, 1}, std::vector<Cell>{{1, 1}});
    EXPECT_TRUE(search.nearest().empty());
    EXPECT_EQ(search.expansions(), 0u);
    // The goal marks of earlier runs are gone: only the new goal counts.
    search.run(map.passable, map.start, std::vector<Cell>{{1, 2}});
    EXPECT_EQ(search.nearest(), (std::vector<Cell>{{1, 2}}));
  }
  EXPECT_THROW(NearestGoalSearch(SearchOptions{static_cast<Connectivity>(6)}), ParameterError);
}

// On random grids with random goal sets, the nearest goals are exactly the
// goals MultiGoalSearch finds at the smallest length, with the same distances
// (the same doubles) and the same paths.
TEST(NearestGoalSearchTest, MatchesMultiGoalSearchOnRandomGrids) {
  std::mt19937_64 rng(20251222);
  int compared = 0;
  for (const SearchOptions options : {kFour, kEight}) {
    MultiGoalSearch multi(options);
    NearestGoalSearch nearest(options);
    for (int trial = 0; trial < 300; ++trial) {
      const int width = 5 + test::uniformIndex(rng, 60);
      const int height = 5 + test::uniformIndex(rng, 60);
      const PassabilityGrid grid =
          trial % 2 == 0 ? test::randomGrid(rng, width, height, 0.3)
                         : test::randomRectangleGrid(rng, width, height, 1 + trial % 12, 6);
      const Cell start = test::randomCell(rng, grid);
      std::vector<Cell> goals;
      const int count = 1 + test::uniformIndex(rng, 40);
      for (int g = 0; g < count; ++g) goals.push_back(test::randomCell(rng, grid));
      if (trial % 7 == 0) goals.push_back(goals.front());  // a repeated goal
      multi.run(grid, start, goals);
      nearest.run(grid, start, goals);
      double best = -1;
      for (std::size_t i = 0; i < goals.size(); ++i) {
        const double length = multi.length(i);
        if (length >= 0 && (best < 0 || length < best)) best = length;
      }
      std::vector<Cell> expected;
      for (std::size_t i = 0; i < goals.size(); ++i) {
        const double length = multi.length(i);
        if (length >= 0 && length <= best + 1e-9 &&
            std::find(expected.begin(), expected.end(), goals[i]) == expected.end()) {
          expected.push_back(goals[i]);
        }
      }
      ASSERT_EQ(sortedCells(nearest.nearest()), sortedCells(expected)) << "trial " << trial;
      for (const Cell goal : expected) {
        ASSERT_EQ(nearest.distance(goal), multi.distance(goal)) << "trial " << trial;
        std::vector<Cell> fast;
        std::vector<Cell> reference;
        nearest.appendPath(goal, fast);
        multi.appendPath(goal, reference);
        ASSERT_EQ(fast, reference) << "trial " << trial;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 300);
}

}  // namespace
}  // namespace scout::search

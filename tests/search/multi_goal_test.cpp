#include "scout/search/multi_goal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "scout/core/error.hpp"
#include "scout/search/astar.hpp"
#include "search_test_util.hpp"

namespace scout::search {
namespace {

using test::fromAscii;
using test::isValidPath;

constexpr SearchOptions kFour{Connectivity::Four};
constexpr SearchOptions kEight{Connectivity::Eight};

TEST(MultiGoalSearchTest, ExactLengthsAndPaths) {
  const auto map = fromAscii({
      "S.#..",
      "..#..",
      "..#.G",
      ".....",
  });
  MultiGoalSearch search(kFour);
  const std::vector<Cell> goals{map.goal, {0, 3}, {1, 0}};
  const std::size_t expanded = search.run(map.passable, map.start, goals);
  EXPECT_GT(expanded, 0u);
  EXPECT_EQ(expanded, search.expansions());
  ASSERT_EQ(search.goalCount(), 3u);
  EXPECT_EQ(search.length(0), 8.0);
  EXPECT_EQ(search.length(1), 3.0);
  EXPECT_EQ(search.length(2), 1.0);
  const std::vector<Cell> expected{{1, 0}, {1, 1}, {1, 2}, {1, 3}, {2, 3}, {3, 3}, {3, 2}, {4, 2}};
  EXPECT_EQ(search.result(0).path, expected);
  EXPECT_EQ(search.result(2).path, (std::vector<Cell>{Cell{1, 0}}));
  EXPECT_EQ(search.distance(map.start), 0.0);
}

TEST(MultiGoalSearchTest, DuplicateGoalsAndTheStartItself) {
  const auto map = fromAscii({
      "S...",
      "....",
      "...G",
  });
  for (const SearchOptions options : {kFour, kEight}) {
    MultiGoalSearch search(options);
    const std::vector<Cell> goals{map.goal, map.start, map.goal, map.start, map.goal};
    search.run(map.passable, map.start, goals);
    AStar astar(options);
    const PathResult expected = astar.find(map.passable, map.start, map.goal);
    for (const std::size_t i : {0u, 2u, 4u}) {
      const PathResult result = search.result(i);
      EXPECT_EQ(result.status, SearchStatus::Found);
      EXPECT_EQ(result.path, expected.path);
      EXPECT_NEAR(result.length, expected.length, 1e-12);
    }
    for (const std::size_t i : {1u, 3u}) {
      const PathResult result = search.result(i);
      EXPECT_EQ(result.status, SearchStatus::Found);
      EXPECT_TRUE(result.path.empty());
      EXPECT_EQ(result.length, 0.0);
      EXPECT_EQ(search.length(i), 0.0);
    }
  }
}

TEST(MultiGoalSearchTest, OnlyTheStartNeedsNoSearch) {
  const auto map = fromAscii({"S.."});
  MultiGoalSearch search(kEight);
  const std::vector<Cell> goals{map.start, map.start};
  EXPECT_EQ(search.run(map.passable, map.start, goals), 0u);
  EXPECT_EQ(search.length(0), 0.0);
  EXPECT_EQ(search.distance(map.start), 0.0);
  EXPECT_LT(search.distance(Cell{1, 0}), 0.0);
  EXPECT_EQ(search.run(map.passable, map.start, {}), 0u);
  EXPECT_EQ(search.goalCount(), 0u);
}

TEST(MultiGoalSearchTest, BlockedAndUnreachableGoals) {
  const auto map = fromAscii({
      "S.#..",
      "..#..",
      "###..",
  });
  MultiGoalSearch search(kEight);
  const std::vector<Cell> goals{{4, 0}, {2, 0}, {9, 9}, {1, 1}};
  search.run(map.passable, map.start, goals);
  EXPECT_EQ(search.status(0), SearchStatus::NoPath);
  EXPECT_EQ(search.status(1), SearchStatus::GoalBlocked);
  EXPECT_EQ(search.status(2), SearchStatus::GoalBlocked);
  EXPECT_EQ(search.status(3), SearchStatus::Found);
  EXPECT_LT(search.length(0), 0.0);
  EXPECT_LT(search.length(1), 0.0);
  EXPECT_NEAR(search.length(3), kSqrt2, 1e-15);
  EXPECT_TRUE(search.result(0).path.empty());
  EXPECT_LT(search.distance(Cell{4, 0}), 0.0);
  EXPECT_LT(search.distance(Cell{-1, 0}), 0.0);
  std::vector<Cell> out;
  EXPECT_THROW(search.appendPath(Cell{4, 0}, out), Error);
  EXPECT_THROW((void)search.result(4), ParameterError);
  EXPECT_THROW((void)search.length(4), ParameterError);
}

TEST(MultiGoalSearchTest, BlockedStart) {
  const auto map = fromAscii({
      "#..",
      "...",
  });
  MultiGoalSearch search(kFour);
  const std::vector<Cell> goals{{2, 1}, {0, 0}, {-1, 0}};
  EXPECT_EQ(search.run(map.passable, Cell{0, 0}, goals), 0u);
  for (std::size_t i = 0; i < goals.size(); ++i) {
    EXPECT_EQ(search.status(i), SearchStatus::StartBlocked);
    EXPECT_LT(search.length(i), 0.0);
  }
  EXPECT_EQ(search.run(map.passable, Cell{5, 5}, goals), 0u);
  EXPECT_EQ(search.status(0), SearchStatus::StartBlocked);
  EXPECT_LT(search.distance(Cell{2, 1}), 0.0);
}

TEST(MultiGoalSearchTest, StopsAtTheLastGoal) {
  PassabilityGrid open(50, 50, 1);
  for (const SearchOptions options : {kFour, kEight}) {
    MultiGoalSearch search(options);
    const std::vector<Cell> near{{26, 25}, {25, 26}};
    const std::size_t expanded = search.run(open, Cell{25, 25}, near);
    EXPECT_LT(expanded, 20u);
    EXPECT_LT(search.distance(Cell{0, 0}), 0.0) << "far cells are not settled";
  }
}

TEST(MultiGoalSearchTest, AppendPathAppends) {
  const auto map = fromAscii({"S..G"});
  MultiGoalSearch search(kFour);
  const std::vector<Cell> goals{map.goal};
  search.run(map.passable, map.start, goals);
  std::vector<Cell> out{{7, 7}};
  search.appendPath(map.goal, out);
  const std::vector<Cell> expected{{7, 7}, {1, 0}, {2, 0}, {3, 0}};
  EXPECT_EQ(out, expected);
}

TEST(MultiGoalSearchTest, RejectsABadConnectivity) {
  EXPECT_THROW(MultiGoalSearch(SearchOptions{static_cast<Connectivity>(0)}), ParameterError);
}

// The binding consequence of the tie-breaking rule: on seeded random grids the
// multi-goal search gives every goal exactly the path and length A* gives it.
TEST(MultiGoalSearchTest, EqualsAStarOnRandomGrids) {
  std::mt19937_64 rng(0x5C0075);
  for (const SearchOptions options : {kFour, kEight}) {
    AStar astar(options);
    MultiGoalSearch search(options);
    PathResult expected;
    std::vector<Cell> goals;
    std::vector<Cell> appended;
    for (int map = 0; map < 120; ++map) {
      const int width = 1 + test::uniformIndex(rng, 60);
      const int height = 1 + test::uniformIndex(rng, 60);
      const double blocked = 0.4 * test::uniform01(rng);
      const PassabilityGrid grid = test::randomGrid(rng, width, height, blocked);
      for (int trial = 0; trial < 4; ++trial) {
        const Cell start = test::randomCell(rng, grid);
        goals.clear();
        const int goal_count = 1 + test::uniformIndex(rng, 20);
        for (int g = 0; g < goal_count; ++g) {
          const std::uint64_t kind = rng() % 8;
          if (kind == 0) {
            goals.push_back(start);
          } else if (kind == 1 && !goals.empty()) {
            goals.push_back(goals[static_cast<std::size_t>(
                test::uniformIndex(rng, static_cast<int>(goals.size())))]);
          } else {
            goals.push_back(test::randomCell(rng, grid));
          }
        }
        search.run(grid, start, goals);
        for (std::size_t i = 0; i < goals.size(); ++i) {
          SCOPED_TRACE(::testing::Message()
                       << "map " << map << " (" << width << " x " << height << ") start " << start
                       << " goal " << goals[i] << " connectivity "
                       << static_cast<int>(options.connectivity));
          astar.find(grid, start, goals[i], expected);
          const PathResult result = search.result(i);
          ASSERT_EQ(result.status, expected.status);
          if (!expected.found()) {
            EXPECT_LT(search.length(i), 0.0);
            continue;
          }
          EXPECT_NEAR(result.length, expected.length, 1e-9);
          EXPECT_EQ(search.length(i), result.length);
          EXPECT_EQ(search.distance(goals[i]), result.length);
          ASSERT_EQ(result.path, expected.path);
          appended.clear();
          search.appendPath(goals[i], appended);
          EXPECT_EQ(appended, result.path);
          EXPECT_TRUE(
              isValidPath(grid, options.connectivity, start, goals[i], result.path, result.length));
        }
      }
    }
  }
}

// The same on larger maps with open areas (many tied shortest paths, long
// searches through every bucket of A*'s open list).
TEST(MultiGoalSearchTest, EqualsAStarOnLargeOpenGrids) {
  std::mt19937_64 rng(77);
  for (const SearchOptions options : {kFour, kEight}) {
    AStar astar(options);
    MultiGoalSearch search(options);
    PathResult expected;
    std::vector<Cell> goals;
    for (int map = 0; map < 6; ++map) {
      const PassabilityGrid grid = map % 2 == 0 ? test::randomRectangleGrid(rng, 220, 180, 60, 25)
                                                : test::randomGrid(rng, 200, 200, 0.3);
      for (int trial = 0; trial < 3; ++trial) {
        const Cell start = test::randomCell(rng, grid);
        goals.clear();
        for (int g = 0; g < 15; ++g) goals.push_back(test::randomCell(rng, grid));
        search.run(grid, start, goals);
        for (std::size_t i = 0; i < goals.size(); ++i) {
          SCOPED_TRACE(::testing::Message()
                       << "map " << map << " start " << start << " goal " << goals[i]
                       << " connectivity " << static_cast<int>(options.connectivity));
          astar.find(grid, start, goals[i], expected);
          const PathResult result = search.result(i);
          ASSERT_EQ(result.status, expected.status);
          if (!expected.found()) continue;
          EXPECT_NEAR(result.length, expected.length, 1e-9);
          ASSERT_EQ(result.path, expected.path);
          EXPECT_TRUE(
              isValidPath(grid, options.connectivity, start, goals[i], result.path, result.length));
        }
      }
    }
  }
}

// A decision's goals on a large map: most near the start, a few far away. The
// 4-connected search hands the far ones over to AStar (far cells stay
// unsettled) and still returns AStar's paths.
TEST(MultiGoalSearchTest, FarGoalsGoToAStarWithTheSamePaths) {
  std::mt19937_64 rng(2024);
  AStar astar(kFour);
  MultiGoalSearch search(kFour);
  PathResult expected;
  int handed_over = 0;
  for (int map = 0; map < 6; ++map) {
    const PassabilityGrid grid = map % 2 == 0 ? test::randomRectangleGrid(rng, 420, 380, 200, 30)
                                              : test::randomGrid(rng, 400, 400, 0.25);
    Cell start = test::randomCell(rng, grid);
    start = {std::clamp(start.x, 40, 80), std::clamp(start.y, 40, 80)};
    if (grid(start) == 0) continue;
    std::vector<Cell> goals;
    while (goals.size() < 15) {
      const Cell c = test::randomCell(rng, grid);
      const bool near = std::abs(c.x - start.x) + std::abs(c.y - start.y) < 30;
      const bool far = c.x > 300 && c.y > 260;
      if ((goals.size() < 12 && near) || (goals.size() >= 12 && far)) goals.push_back(c);
    }
    search.run(grid, start, goals);
    handed_over += search.distance(Cell{start.x + 200, start.y}) < 0 ? 1 : 0;
    for (std::size_t i = 0; i < goals.size(); ++i) {
      SCOPED_TRACE(::testing::Message()
                   << "map " << map << " start " << start << " goal " << goals[i]);
      astar.find(grid, start, goals[i], expected);
      const PathResult result = search.result(i);
      ASSERT_EQ(result.status, expected.status);
      if (!expected.found()) continue;
      EXPECT_EQ(result.length, expected.length);
      EXPECT_EQ(search.distance(goals[i]), expected.length);
      ASSERT_EQ(result.path, expected.path);
      std::vector<Cell> appended{Cell{-1, -1}};
      search.appendPath(goals[i], appended);
      ASSERT_EQ(appended.size(), expected.path.size() + 1);
      EXPECT_TRUE(std::equal(expected.path.begin(), expected.path.end(), appended.begin() + 1));
    }
  }
  EXPECT_GE(handed_over, 4) << "the far goals should have gone to AStar";
}

}  // namespace
}  // namespace scout::search

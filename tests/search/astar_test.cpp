#include "scout/search/astar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "scout/core/error.hpp"
#include "search_test_util.hpp"

namespace scout::search {
namespace {

using test::fromAscii;
using test::isValidPath;

constexpr SearchOptions kFour{Connectivity::Four};
constexpr SearchOptions kEight{Connectivity::Eight};

TEST(AStarTest, GoesAroundAWallFourConnected) {
  const auto map = fromAscii({
      "S.#..",
      "..#..",
      "..#.G",
      ".....",
  });
  AStar astar(kFour);
  const PathResult result = astar.find(map.passable, map.start, map.goal);
  ASSERT_EQ(result.status, SearchStatus::Found);
  EXPECT_EQ(result.length, 8.0);
  // Back from the goal "up" is tried first, then "left": the walk back climbs
  // column 1 to the start, so the forward path goes down column 1 first.
  const std::vector<Cell> expected{{1, 0}, {1, 1}, {1, 2}, {1, 3}, {2, 3}, {3, 3}, {3, 2}, {4, 2}};
  EXPECT_EQ(result.path, expected);
  EXPECT_GT(astar.expansions(), 0u);
}

TEST(AStarTest, GoesAroundAWallEightConnected) {
  const auto map = fromAscii({
      "S..#...",
      "...#...",
      "...#..G",
      ".......",
  });
  AStar astar(kEight);
  const PathResult result = astar.find(map.passable, map.start, map.goal);
  ASSERT_TRUE(result.found());
  // (2, 2) -> (3, 3) and (3, 3) -> (4, 2) would cut the wall's corner.
  EXPECT_NEAR(result.length, 4.0 + 3.0 * kSqrt2, 1e-12);
  const std::vector<Cell> expected{{1, 1}, {2, 2}, {2, 3}, {3, 3}, {4, 3}, {5, 2}, {6, 2}};
  EXPECT_EQ(result.path, expected);
}

TEST(AStarTest, TieBreakingFourConnectedOpenGrid) {
  const auto map = fromAscii({
      "S..",
      "...",
      "..G",
  });
  AStar astar(kFour);
  const PathResult result = astar.find(map.passable, map.start, map.goal);
  ASSERT_TRUE(result.found());
  EXPECT_EQ(result.length, 4.0);
  // Back from (2, 2): up to (2, 1), up to (2, 0), left to (1, 0), left to start.
  const std::vector<Cell> expected{{1, 0}, {2, 0}, {2, 1}, {2, 2}};
  EXPECT_EQ(result.path, expected);
}

TEST(AStarTest, TieBreakingEightConnectedOpenGrid) {
  const auto map = fromAscii({
      "S...",
      "...G",
  });
  AStar astar(kEight);
  const PathResult result = astar.find(map.passable, map.start, map.goal);
  ASSERT_TRUE(result.found());
  EXPECT_NEAR(result.length, 2.0 + kSqrt2, 1e-12);
  // Back from (3, 1): up (3, 0) is 3 away, one too many; left (2, 1) fits. From
  // (1, 1) only the up-left diagonal to the start fits.
  const std::vector<Cell> expected{{1, 1}, {2, 1}, {3, 1}};
  EXPECT_EQ(result.path, expected);
}

TEST(AStarTest, NoPathWhenWalledOff) {
  const auto map = fromAscii({
      "S.#..",
      "..#.G",
      "###..",
  });
  for (const SearchOptions options : {kFour, kEight}) {
    AStar astar(options);
    const PathResult result = astar.find(map.passable, map.start, map.goal);
    EXPECT_EQ(result.status, SearchStatus::NoPath);
    EXPECT_TRUE(result.path.empty());
    EXPECT_FALSE(result.found());
  }
}

TEST(AStarTest, DiagonalGapIsNotAPassage) {
  // Eight-connected, the only ways out would squeeze diagonally between two
  // walls: (1, 1) -> (2, 2) and (0, 2) -> (1, 3).
  const auto map = fromAscii({
      "S.#..",
      "..#..",
      ".#...",
      "#...G",
  });
  AStar astar(kEight);
  EXPECT_EQ(astar.find(map.passable, map.start, map.goal).status, SearchStatus::NoPath);
  const auto squeezed = fromAscii({
      "S#",
      "#G",
  });
  EXPECT_EQ(astar.find(squeezed.passable, squeezed.start, squeezed.goal).status,
            SearchStatus::NoPath);
}

TEST(AStarTest, RefusesToCutACorner) {
  const auto map = fromAscii({
      "S#",
      ".G",
  });
  AStar astar(kEight);
  const PathResult result = astar.find(map.passable, map.start, map.goal);
  ASSERT_TRUE(result.found());
  EXPECT_EQ(result.length, 2.0);
  const std::vector<Cell> expected{{0, 1}, {1, 1}};
  EXPECT_EQ(result.path, expected);

  const auto open = fromAscii({
      "S.",
      ".G",
  });
  const PathResult diagonal = astar.find(open.passable, open.start, open.goal);
  ASSERT_TRUE(diagonal.found());
  EXPECT_NEAR(diagonal.length, kSqrt2, 1e-15);
  EXPECT_EQ(diagonal.path, std::vector<Cell>{open.goal});
}

TEST(AStarTest, StartEqualsGoal) {
  const auto map = fromAscii({
      "...",
      ".S.",
      "...",
  });
  for (const SearchOptions options : {kFour, kEight}) {
    AStar astar(options);
    const PathResult result = astar.find(map.passable, map.start, map.start);
    EXPECT_EQ(result.status, SearchStatus::Found);
    EXPECT_TRUE(result.path.empty());
    EXPECT_EQ(result.length, 0.0);
  }
}

TEST(AStarTest, BlockedOrOutsideStartAndGoal) {
  const auto map = fromAscii({
      "S.#",
      "...",
  });
  AStar astar(kFour);
  EXPECT_EQ(astar.find(map.passable, Cell{2, 0}, Cell{0, 0}).status, SearchStatus::StartBlocked);
  EXPECT_EQ(astar.find(map.passable, Cell{-1, 0}, Cell{0, 0}).status, SearchStatus::StartBlocked);
  EXPECT_EQ(astar.find(map.passable, Cell{0, 2}, Cell{0, 0}).status, SearchStatus::StartBlocked);
  EXPECT_EQ(astar.find(map.passable, Cell{0, 0}, Cell{2, 0}).status, SearchStatus::GoalBlocked);
  EXPECT_EQ(astar.find(map.passable, Cell{0, 0}, Cell{3, 1}).status, SearchStatus::GoalBlocked);
  // Both blocked: the start is reported.
  EXPECT_EQ(astar.find(map.passable, Cell{2, 0}, Cell{2, 0}).status, SearchStatus::StartBlocked);
  EXPECT_EQ(astar.expansions(), 0u);
}

TEST(AStarTest, StatusNames) {
  EXPECT_STREQ(toString(SearchStatus::Found), "found");
  EXPECT_STREQ(toString(SearchStatus::NoPath), "no path");
  EXPECT_STREQ(toString(SearchStatus::StartBlocked), "start blocked");
  EXPECT_STREQ(toString(SearchStatus::GoalBlocked), "goal blocked");
}

TEST(AStarTest, RejectsABadConnectivity) {
  EXPECT_THROW(AStar(SearchOptions{static_cast<Connectivity>(6)}), ParameterError);
}

TEST(AStarTest, ReusesBuffersAcrossGridSizes) {
  AStar astar(kEight);
  const auto small = fromAscii({"S.G"});
  const auto large = fromAscii({
      "S.....",
      "......",
      ".....G",
  });
  for (int round = 0; round < 3; ++round) {
    EXPECT_EQ(astar.find(small.passable, small.start, small.goal).length, 2.0);
    EXPECT_NEAR(astar.find(large.passable, large.start, large.goal).length, 3.0 + 2.0 * kSqrt2,
                1e-12);
  }
}

// Seeded property test: A* lengths and paths equal the plain reference (full
// Dijkstra plus the documented walk back) on random grids.
TEST(AStarTest, MatchesReferenceOnRandomGrids) {
  std::mt19937_64 rng(20240611);
  for (const SearchOptions options : {kFour, kEight}) {
    AStar astar(options);
    PathResult result;
    for (int map = 0; map < 60; ++map) {
      const int width = 1 + test::uniformIndex(rng, 40);
      const int height = 1 + test::uniformIndex(rng, 40);
      const double blocked = 0.45 * test::uniform01(rng);
      const PassabilityGrid grid = test::randomGrid(rng, width, height, blocked);
      for (int trial = 0; trial < 5; ++trial) {
        const Cell start = test::randomCell(rng, grid);
        const test::ReferenceSearch reference(grid, options.connectivity, start);
        for (int g = 0; g < 8; ++g) {
          const Cell goal = test::randomCell(rng, grid);
          astar.find(grid, start, goal, result);
          SCOPED_TRACE(::testing::Message()
                       << "map " << map << " start " << start << " goal " << goal
                       << " connectivity " << static_cast<int>(options.connectivity));
          if (!test::passableAt(grid, start)) {
            EXPECT_EQ(result.status, SearchStatus::StartBlocked);
          } else if (!test::passableAt(grid, goal)) {
            EXPECT_EQ(result.status, SearchStatus::GoalBlocked);
          } else if (std::isinf(reference.distance(goal))) {
            EXPECT_EQ(result.status, SearchStatus::NoPath);
          } else {
            ASSERT_EQ(result.status, SearchStatus::Found);
            EXPECT_NEAR(result.length, reference.distance(goal), 1e-9);
            EXPECT_EQ(result.path, reference.path(goal));
            EXPECT_TRUE(
                isValidPath(grid, options.connectivity, start, goal, result.path, result.length));
          }
        }
      }
    }
  }
}

// 4-connected A* settles cells with f equal to the length only where the walk
// back asks (onTiedPath). On large, nearly open grids, where almost every cell
// of the box between start and goal lies on a shortest path, the paths must
// still be the reference's, and far fewer cells than the box are expanded.
// Finds paths between random passable cells of `maps` random grids (sides
// side0 + [0, spread), obstacle fraction from `blocked(map)`) and checks each
// against the plain Dijkstra; `after` sees the AStar after every find.
template <typename Blocked, typename After>
void checkRandomPathsAgainstTheReference(std::uint64_t seed, int maps, int side0, int spread,
                                         const Blocked& blocked_for, const After& after) {
  std::mt19937_64 rng(seed);
  AStar astar(kFour);
  PathResult result;
  for (int map = 0; map < maps; ++map) {
    const int width = side0 + test::uniformIndex(rng, spread);
    const int height = side0 + test::uniformIndex(rng, spread);
    const double blocked = blocked_for(map, rng);
    const PassabilityGrid grid = test::randomGrid(rng, width, height, blocked);
    for (int trial = 0; trial < 3; ++trial) {
      const Cell start = test::randomCell(rng, grid);
      if (!test::passableAt(grid, start)) continue;
      const test::ReferenceSearch reference(grid, Connectivity::Four, start);
      for (int g = 0; g < 6; ++g) {
        const Cell goal = test::randomCell(rng, grid);
        if (!test::passableAt(grid, goal) || std::isinf(reference.distance(goal))) continue;
        astar.find(grid, start, goal, result);
        SCOPED_TRACE(::testing::Message() << "map " << map << " start " << start << " goal " << goal
                                          << " blocked " << blocked);
        ASSERT_EQ(result.status, SearchStatus::Found);
        EXPECT_EQ(result.length, reference.distance(goal));
        EXPECT_EQ(result.path, reference.path(goal));
        after(astar);
      }
    }
  }
}

TEST(AStarTest, TiesAreDecidedOnDemandWithTheSamePaths) {
  checkRandomPathsAgainstTheReference(
      20261216, 12, 60, 140,
      [](int map, std::mt19937_64& rng) { return map < 3 ? 0.0 : 0.15 * test::uniform01(rng); },
      [](const AStar&) {});
  // An open grid: the box holds 181 x 161 cells, all on shortest paths.
  AStar astar(kFour);
  PathResult result;
  const PassabilityGrid open(200, 200, 1);
  const Cell start{10, 10};
  const Cell goal{190, 170};
  astar.find(open, start, goal, result);
  const test::ReferenceSearch reference(open, Connectivity::Four, start);
  EXPECT_EQ(result.path, reference.path(goal));
  EXPECT_LT(astar.expansions(), std::size_t{4 * 340});
  EXPECT_FALSE(astar.settledEveryTie());
}

// Where walls leave few ties, the search settles all of them and the walk back
// decides nothing on demand; both ways give the reference's paths.
TEST(AStarTest, TiesSettledInTheSearchOrOnDemandGiveTheSamePaths) {
  int settled = 0;
  int on_demand = 0;
  checkRandomPathsAgainstTheReference(
      20261218, 16, 40, 80,
      [](int, std::mt19937_64& rng) { return 0.05 + 0.4 * test::uniform01(rng); },
      [&](const AStar& astar) { ++(astar.settledEveryTie() ? settled : on_demand); });
  EXPECT_GT(settled, 20);
  EXPECT_GT(on_demand, 20);
}

}  // namespace
}  // namespace scout::search

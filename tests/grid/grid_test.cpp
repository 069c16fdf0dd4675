#include "scout/grid/grid.hpp"

#include <gtest/gtest.h>

#include "scout/grid/motion.hpp"

namespace scout {
namespace {

TEST(Grid, RowMajorIndexing) {
  Grid<int> grid(4, 3, 0);
  EXPECT_EQ(grid.size(), 12u);
  EXPECT_EQ(grid.index(Cell{1, 2}), 9u);
  EXPECT_EQ(grid.cell(9), (Cell{1, 2}));
  grid(Cell{3, 1}) = 7;
  EXPECT_EQ(grid[7], 7);
}

TEST(Grid, ContainsAndCheckedAccess) {
  Grid<int> grid(2, 2, 1);
  EXPECT_TRUE(grid.contains(Cell{1, 1}));
  EXPECT_FALSE(grid.contains(Cell{2, 0}));
  EXPECT_FALSE(grid.contains(Cell{0, -1}));
  EXPECT_THROW(grid.at(Cell{2, 0}), std::out_of_range);
  EXPECT_EQ(grid.at(Cell{1, 0}), 1);
}

TEST(Grid, ValueSemantics) {
  Grid<int> a(3, 3, 0);
  Grid<int> b = a;
  b(Cell{0, 0}) = 5;
  EXPECT_EQ(a(Cell{0, 0}), 0);
  EXPECT_FALSE(a == b);
  b(Cell{0, 0}) = 0;
  EXPECT_TRUE(a == b);
}

TEST(Grid, NegativeSizeThrows) { EXPECT_THROW(Grid<int>(-1, 3), std::invalid_argument); }

TEST(Motion, NoCornerCutting) {
  // Free everywhere but (1, 0): the diagonal (0,0) -> (1,1) passes that corner.
  const auto passable = [](Cell c) {
    return c.x >= 0 && c.y >= 0 && c.x < 2 && c.y < 2 && !(c.x == 1 && c.y == 0);
  };
  EXPECT_FALSE(canStep(passable, Cell{0, 0}, Cell{1, 1}));
  EXPECT_TRUE(canStep(passable, Cell{0, 0}, Cell{0, 1}));
  EXPECT_FALSE(canStep(passable, Cell{0, 0}, Cell{1, 0}));
}

TEST(Motion, Heuristics) {
  EXPECT_DOUBLE_EQ(distanceHeuristic(Connectivity::Four, Cell{0, 0}, Cell{3, 4}), 7.0);
  EXPECT_DOUBLE_EQ(distanceHeuristic(Connectivity::Eight, Cell{0, 0}, Cell{3, 4}),
                   1.0 + 3 * kSqrt2);
  EXPECT_EQ(neighbourCount(Connectivity::Four), 4);
  EXPECT_DOUBLE_EQ(stepCost(Cell{1, -1}), kSqrt2);
}

}  // namespace
}  // namespace scout

#include "scout/grid/components.hpp"

#include <gtest/gtest.h>

#include "scout/grid/start_cell.hpp"
#include "support/ascii_grid.hpp"

namespace scout {
namespace {

using testing::asciiGrid;

TEST(Components, CountsAndSizes) {
  const auto grid = asciiGrid({
      "..#...",
      "..#...",
      "######",
      ".#....",
  });
  const Components c = freeComponents(grid);
  ASSERT_EQ(c.count(), 4u);
  EXPECT_EQ(c.sizes[0], 4u);
  EXPECT_EQ(c.sizes[1], 6u);
  EXPECT_EQ(c.sizes[2], 1u);
  EXPECT_EQ(c.sizes[3], 4u);
  EXPECT_EQ(c.largest(), 1);
  EXPECT_EQ(c.label(Cell{2, 0}), -1);
}

TEST(Components, DiagonalsJoinOnlyWithoutCornerCutting) {
  const auto grid = asciiGrid({
      ".#",
      "#.",
  });
  EXPECT_EQ(freeComponents(grid, Connectivity::Four).count(), 2u);
  // The diagonal passes between two occupied cells: still not allowed.
  EXPECT_EQ(freeComponents(grid, Connectivity::Eight).count(), 2u);
  const auto open = asciiGrid({
      "..",
      "#.",
  });
  EXPECT_EQ(freeComponents(open, Connectivity::Eight).count(), 1u);
}

TEST(Components, ReachableFromBlockedStartIsEmpty) {
  const auto grid = asciiGrid({"#."});
  const Mask r = reachableFrom(grid, Cell{0, 0}, Connectivity::Four);
  EXPECT_EQ(r[0] + r[1], 0);
}

TEST(StartCell, InLargestComponentAndSeeded) {
  const auto grid = asciiGrid({
      "...#.",
      "...#.",
      "####.",
      ".....",
  });
  const Components c = freeComponents(grid);
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const auto start = drawStartCell(grid, seed);
    ASSERT_TRUE(start.has_value());
    EXPECT_EQ(c.label(*start), c.largest());
    EXPECT_EQ(*start, *drawStartCell(grid, seed));
  }
  EXPECT_FALSE(drawStartCell(asciiGrid({"##"}), 1).has_value());
}

}  // namespace
}  // namespace scout

#include "scout/world/coverage.hpp"

#include <gtest/gtest.h>

#include "support/ascii_grid.hpp"

namespace scout {
namespace {

TEST(Coverage, ReachableAndCoverableSets) {
  const auto truth = testing::asciiGrid({
      "..#...",
      "..#.#.",
      "###.#.",
      "......",
  });
  // From (0,0): R is the 2 x 2 pocket; C adds the walls around it.
  const CoverageTarget pocket = coverageTarget(truth, Cell{0, 0}, Connectivity::Four);
  EXPECT_EQ(pocket.reachable_count, 4u);
  EXPECT_EQ(pocket.coverable_count, 9u);
  EXPECT_EQ(pocket.coverable(Cell{2, 2}), 1);
  EXPECT_EQ(pocket.coverable(Cell{3, 0}), 0);
  // From (5,3): everything but the pocket; the pocket's cells are outside C.
  const CoverageTarget big = coverageTarget(truth, Cell{5, 3}, Connectivity::Four);
  EXPECT_EQ(big.reachable_count, 13u);
  EXPECT_EQ(big.coverable(Cell{0, 0}), 0);
  EXPECT_EQ(big.coverable(Cell{1, 2}), 1);  // a wall bounding R
  EXPECT_EQ(big.coverable(Cell{1, 1}), 0);  // free, but neither in R nor next to it
}

TEST(Coverage, CoveredCountCountsOnlyC) {
  const auto truth = testing::asciiGrid({".#", "##"});
  const CoverageTarget t = coverageTarget(truth, Cell{0, 0}, Connectivity::Four);
  EXPECT_EQ(t.coverable_count, 4u);
  Mask explored(2, 2, 0);
  explored(Cell{1, 1}) = 1;
  EXPECT_EQ(coveredCount(explored, t), 1u);
  EXPECT_EQ(coverageTarget(truth, Cell{1, 0}, Connectivity::Four).coverable_count, 0u);
}

}  // namespace
}  // namespace scout

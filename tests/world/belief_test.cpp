#include "scout/world/belief.hpp"

#include <gtest/gtest.h>

#include "support/ascii_grid.hpp"

namespace scout {
namespace {

TEST(Belief, ScanCopiesTruthAndCountsNewCells) {
  const auto truth = testing::asciiGrid({
      "#....",
      ".....",
      "..#..",
      ".....",
  });
  Belief belief(truth.width(), truth.height());
  const Footprint fp(SensorModel{SensorShape::Square, 1, false});
  std::vector<Cell> fresh;
  EXPECT_EQ(belief.scan(truth, Cell{1, 1}, fp, [&fresh](Cell c) { fresh.push_back(c); }), 9u);
  EXPECT_EQ(fresh.size(), 9u);
  EXPECT_EQ(belief.exploredCount(), 9u);
  EXPECT_TRUE(belief.knownOccupied(Cell{0, 0}));
  EXPECT_TRUE(belief.knownOccupied(Cell{2, 2}));
  EXPECT_EQ(belief.map()(Cell{1, 1}), CellState::Free);
  EXPECT_EQ(belief.map()(Cell{4, 3}), CellState::Unknown);
  // A second scan one cell right sees three new cells only.
  EXPECT_EQ(belief.scan(truth, Cell{2, 1}, fp), 3u);
  EXPECT_EQ(belief.exploredCount(), 12u);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_EQ(belief.mask()[i] != 0, belief.map()[i] != CellState::Unknown);
  }
}

TEST(PredictScan, MarksTheFootprintOnACopy) {
  Belief belief(6, 6);
  Mask temp = belief.mask();
  const Footprint fp(SensorModel{SensorShape::Square, 1, false});
  EXPECT_EQ(predictScan(temp, belief.map(), Cell{0, 0}, kInitialHeading, fp), 4u);
  EXPECT_EQ(predictScan(temp, belief.map(), Cell{1, 0}, {1, 0}, fp), 2u);
  EXPECT_EQ(belief.exploredCount(), 0u);
}

}  // namespace
}  // namespace scout

#include "scout/world/belief.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "scout/core/random.hpp"
#include "scout/grid/random_rectangles.hpp"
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

// scanSquareEdge (the leading edge only) against the full scan on random walks
// of every step direction, borders included: the same new cells, in the same
// order, and the same belief.
TEST(Belief, SquareEdgeScanEqualsTheFullScan) {
  for (const int radius : {1, 3, 5}) {
    const SensorModel sensor(SensorShape::Square, radius);
    const Footprint footprint(sensor);
    const OccupancyGrid truth = generateRandomRectangles(RandomRectanglesParams{}, 7);
    Belief full(truth.width(), truth.height());
    Belief edge(truth.width(), truth.height());
    Cell agent{truth.width() / 2, truth.height() / 2};
    full.scan(truth, agent, footprint);
    edge.scan(truth, agent, footprint);
    Rng rng(static_cast<std::uint64_t>(radius));
    for (int step = 0; step < 400; ++step) {
      Cell d{0, 0};
      while (d == Cell{0, 0}) {
        d = Cell{static_cast<int>(rng.index(3)) - 1, static_cast<int>(rng.index(3)) - 1};
      }
      const Cell next = agent + d;
      if (!truth.contains(next)) continue;
      agent = next;
      std::vector<Cell> seen_full, seen_edge;
      const std::size_t fresh_full =
          full.scan(truth, agent, d, footprint, [&](Cell c) { seen_full.push_back(c); });
      const std::size_t fresh_edge =
          edge.scanSquareEdge(truth, agent, d, radius, [&](Cell c) { seen_edge.push_back(c); });
      ASSERT_EQ(fresh_full, fresh_edge) << "radius " << radius << " step " << step;
      ASSERT_EQ(seen_full, seen_edge) << "radius " << radius << " step " << step;
    }
    EXPECT_EQ(full.exploredLog(), edge.exploredLog());
    EXPECT_EQ(full.map(), edge.map());
    EXPECT_EQ(full.exploredCount(), edge.exploredCount());
    EXPECT_GT(full.exploredCount(), 200u);
  }
}

}  // namespace
}  // namespace scout

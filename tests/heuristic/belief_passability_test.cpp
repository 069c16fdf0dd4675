#include "scout/heuristic/belief_passability.hpp"

#include <gtest/gtest.h>

#include "scout/core/random.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"

namespace scout {
namespace {

bool sameCells(const search::PassabilityGrid& a, const search::PassabilityGrid& b) {
  if (a.width() != b.width() || a.height() != b.height()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] != b[i]) return false;
  }
  return true;
}

// Scans along a random walk: after every few scans the incremental grid equals
// a fresh makePassability; a second belief (another identity) is rebuilt, and
// so is the first again when it comes back.
TEST(BeliefPassability, EqualsAFreshGridAlongRandomScans) {
  RandomRectanglesParams params;
  params.width = 40;
  params.height = 30;
  const OccupancyGrid truth = generateRandomRectangles(params, 5);
  const Footprint footprint(SensorModel{SensorShape::Square, 3, false});
  Belief belief(truth.width(), truth.height());
  Belief other(truth.width(), truth.height());
  other.scan(truth, *drawStartCell(truth, 9), footprint);
  BeliefPassability incremental;
  Rng rng(3);
  int compared = 0;
  for (int step = 0; step < 200; ++step) {
    const Cell c{static_cast<int>(rng.index(static_cast<std::size_t>(truth.width()))),
                 static_cast<int>(rng.index(static_cast<std::size_t>(truth.height())))};
    belief.scan(truth, c, footprint);
    if (step % 7 != 0) continue;
    const Belief& seen = step % 21 == 0 ? other : belief;
    ASSERT_TRUE(sameCells(incremental.update(seen),
                          search::makePassability(seen.map(), search::UnknownPolicy::Free)))
        << "step " << step;
    ++compared;
  }
  EXPECT_GT(compared, 20);
  // Some cells are blocked and some pass, so a grid of one value would fail.
  const auto& grid = incremental.update(belief);
  std::size_t blocked = 0;
  for (std::size_t i = 0; i < grid.size(); ++i) blocked += grid[i] == 0 ? 1 : 0;
  EXPECT_GT(blocked, 0u);
  EXPECT_LT(blocked, grid.size());
}

}  // namespace
}  // namespace scout

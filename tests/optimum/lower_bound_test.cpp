#include "scout/optimum/lower_bound.hpp"

#include <gtest/gtest.h>

#include "scout/core/error.hpp"
#include "support/ascii_grid.hpp"

namespace scout::optimum {
namespace {

TEST(LowerBound, CorridorBoundsAreExact) {
  // From the left end with the square r = 1 sensor: the right wall at x = 9 is
  // seen only from x = 8 (7 steps away); each step newly explores at most one
  // column of 3 cells of C, and 30 - 9 cells are left after the first scan.
  const OccupancyGrid truth = testing::asciiGrid({
      "##########",  //
      "#........#",  //
      "##########",
  });
  const CoverageProblem problem(truth, Cell{1, 1}, SensorModel(SensorShape::Square, 1),
                                Connectivity::Four);
  const LowerBound lb = lowerBound(problem);
  EXPECT_EQ(lb.farthest, 7);
  EXPECT_EQ(lb.area, 7);  // 21 / 3
  EXPECT_EQ(lb.lp.status, LpStatus::Optimal);
  EXPECT_EQ(lb.lp.steps, 7);
  EXPECT_LE(lb.region_tree, 7);
  EXPECT_EQ(lb.steps, std::max({lb.farthest, lb.area, lb.region_tree, lb.lp.steps}));
}

TEST(LowerBound, LpOffAndTooLarge) {
  const OccupancyGrid truth = testing::asciiGrid({
      "#######",  //
      "#.....#",  //
      "#.....#",  //
      "#######",
  });
  const CoverageProblem problem(truth, Cell{1, 1}, SensorModel(SensorShape::Square, 1),
                                Connectivity::Four);
  LowerBoundParams params;
  params.lp = false;
  EXPECT_EQ(lowerBound(problem, params).lp.status, LpStatus::Off);
  params.lp = true;
  params.lp_params.max_nonzeros = 10;
  EXPECT_EQ(lowerBound(problem, params).lp.status, LpStatus::TooLarge);
}

TEST(LowerBound, RefusesBadParameters) {
  LowerBoundParams p;
  p.max_witnesses = -1;
  EXPECT_THROW(p.validate(), ParameterError);
  p = {};
  p.lp_params.time_limit_s = -1;
  try {
    p.validate();
    FAIL() << "a negative LP time limit accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "lp_time_limit_s");
  }
}

}  // namespace
}  // namespace scout::optimum

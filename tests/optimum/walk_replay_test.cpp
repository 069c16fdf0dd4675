#include "scout/optimum/walk_replay.hpp"

#include <gtest/gtest.h>

#include "scout/core/error.hpp"
#include "support/ascii_grid.hpp"

namespace scout::optimum {
namespace {

// A corridor of 8 free cells: with the square r = 1 sensor a walk from the
// left end must reach x = 8 to see the right wall at x = 9 (C holds the walls).
const std::initializer_list<std::string> kCorridor{
    "##########",  //
    "#S.......#",  //
    "##########",
};

TEST(WalkReplay, CompleteOnlyWhenAllOfCIsSeen) {
  const OccupancyGrid truth = testing::asciiGrid(kCorridor);
  const CoverageProblem problem(truth, Cell{1, 1}, SensorModel(SensorShape::Square, 1),
                                Connectivity::Four);
  std::vector<Cell> walk{{1, 1}};
  for (int x = 2; x <= 8; ++x) walk.push_back({x, 1});
  const WalkReplay full = replayWalk(problem, walk);
  EXPECT_TRUE(full.complete);
  EXPECT_EQ(full.steps_to_done, 7);
  EXPECT_EQ(full.covered, problem.targetCount());
  walk.pop_back();
  const WalkReplay part = replayWalk(problem, walk);
  EXPECT_FALSE(part.complete);
  EXPECT_EQ(part.steps_to_done, -1);
  EXPECT_LT(part.covered, problem.targetCount());
}

TEST(WalkReplay, RefusesIllegalWalks) {
  const OccupancyGrid truth = testing::asciiGrid(kCorridor);
  const CoverageProblem problem(truth, Cell{1, 1}, SensorModel(SensorShape::Square, 1),
                                Connectivity::Four);
  const std::vector<Cell> jump{{1, 1}, {3, 1}};
  EXPECT_THROW(replayWalk(problem, jump), Error);
  const std::vector<Cell> wrong_start{{2, 1}, {3, 1}};
  EXPECT_THROW(replayWalk(problem, wrong_start), Error);
  const std::vector<Cell> into_wall{{1, 1}, {1, 0}};
  EXPECT_THROW(replayWalk(problem, into_wall), Error);
}

}  // namespace
}  // namespace scout::optimum

#include "scout/optimum/exact_search.hpp"

#include <gtest/gtest.h>

#include "scout/core/error.hpp"
#include "scout/optimum/walk_replay.hpp"
#include "support/ascii_grid.hpp"

namespace scout::optimum {
namespace {

TEST(ExactSearch, CorridorFromTheMiddle) {
  // From x = 4 the square r = 1 sensor sees x = 3 .. 5; both walls (x = 0 and
  // x = 9) must be seen: go left to x = 1 (3 steps), then right to x = 8 (7).
  const OccupancyGrid truth = testing::asciiGrid({
      "##########",  //
      "#........#",  //
      "##########",
  });
  const CoverageProblem problem(truth, Cell{4, 1}, SensorModel(SensorShape::Square, 1),
                                Connectivity::Four);
  const ExactResult r = exactSearch(problem);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.steps, 3 + 7);
  ASSERT_EQ(r.walk.size(), 11u);
  const WalkReplay replay = replayWalk(problem, r.walk);
  EXPECT_TRUE(replay.complete);
  EXPECT_EQ(replay.steps_to_done, r.steps);
}

TEST(ExactSearch, EndRuleWithUnexploredCells) {
  // done_unexplored = 2: the two free cells at the right end may stay unseen.
  const OccupancyGrid truth = testing::asciiGrid({
      "##########",  //
      "#........#",  //
      "##########",
  });
  const CoverageProblem problem(truth, Cell{1, 1}, SensorModel(SensorShape::Square, 1),
                                Connectivity::Four, 2);
  const ExactResult r = exactSearch(problem);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.steps, 4);  // at (5, 1) the free cells up to x = 6 are seen
}

TEST(ExactSearch, StateCapIsAValue) {
  const OccupancyGrid truth = testing::asciiGrid({
      "#########",  //
      "#.......#",  //
      "#.......#",  //
      "#.......#",  //
      "#########",
  });
  const CoverageProblem problem(truth, Cell{1, 1}, SensorModel(SensorShape::Square, 1),
                                Connectivity::Four);
  ExactParams params;
  params.max_states = 5;
  const ExactResult r = exactSearch(problem, params);
  EXPECT_EQ(r.status, ExactStatus::StateCap);
  EXPECT_FALSE(r.solved());
  params.max_states = 0;
  EXPECT_THROW(exactSearch(problem, params), ParameterError);
}

}  // namespace
}  // namespace scout::optimum

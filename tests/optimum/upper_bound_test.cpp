#include "scout/optimum/upper_bound.hpp"

#include <gtest/gtest.h>

#include "scout/core/error.hpp"
#include "scout/optimum/walk_replay.hpp"
#include "support/ascii_grid.hpp"

namespace scout::optimum {
namespace {

const std::initializer_list<std::string> kRooms{
    "############",  //
    "#S...#.....#",  //
    "#....#.....#",  //
    "#..........#",  //
    "######.#####",  //
    "#..........#",  //
    "#.####.###.#",  //
    "#..........#",  //
    "############",
};

TEST(UpperBound, WalkReplaysToCompleteCoverage) {
  const OccupancyGrid truth = testing::asciiGrid(kRooms);
  for (const int radius : {1, 2, 3}) {
    const CoverageProblem problem(truth, testing::findMark(kRooms, 'S'),
                                  SensorModel(SensorShape::Square, radius), Connectivity::Four);
    const UpperBound ub = upperBound(problem);
    ASSERT_EQ(ub.status, BoundStatus::Found);
    ASSERT_EQ(ub.walk.size(), static_cast<std::size_t>(ub.steps) + 1);
    const WalkReplay replay = replayWalk(problem, ub.walk);
    EXPECT_TRUE(replay.complete) << "r = " << radius;
    // The walk ends the moment the end rule is met.
    EXPECT_EQ(replay.steps_to_done, ub.steps) << "r = " << radius;
    EXPECT_LE(ub.steps, ub.greedy_steps);
    EXPECT_EQ(ub.fixes, 0);
  }
}

TEST(UpperBound, EightConnectedTravel) {
  const OccupancyGrid truth = testing::asciiGrid(kRooms);
  const CoverageProblem problem(truth, testing::findMark(kRooms, 'S'),
                                SensorModel(SensorShape::Square, 1), Connectivity::Eight);
  const UpperBound ub = upperBound(problem);
  ASSERT_EQ(ub.status, BoundStatus::Found);
  EXPECT_TRUE(replayWalk(problem, ub.walk).complete);
  EXPECT_GE(ub.travel, static_cast<double>(ub.steps));
  EXPECT_LE(ub.travel, 1.4142135623730951 * static_cast<double>(ub.steps) + 1e-9);
}

TEST(UpperBound, InfeasibleWhenACellIsNeverSeen) {
  // Circle r = 1 sees only the 4-neighbours: the wall corner at (0, 0) of the
  // one-cell room is in C but no reachable cell sees it.
  const OccupancyGrid truth = testing::asciiGrid({
      "###",  //
      "#.#",  //
      "###",
  });
  const CoverageProblem problem(truth, Cell{1, 1}, SensorModel(SensorShape::Circle, 1),
                                Connectivity::Four);
  EXPECT_FALSE(problem.feasible());
  EXPECT_EQ(upperBound(problem).status, BoundStatus::Infeasible);
}

TEST(UpperBound, RefusesBadParameters) {
  UpperBoundParams p;
  p.exponents.clear();
  EXPECT_THROW(p.validate(), ParameterError);
  p = {};
  p.exponents = {9.0};
  EXPECT_THROW(p.validate(), ParameterError);
  p = {};
  p.time_limit_s = 0;
  try {
    p.validate();
    FAIL() << "time limit 0 accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "time_limit_s");
    EXPECT_NE(std::string(e.what()).find("(0, 86400]"), std::string::npos);
  }
  p = {};
  p.max_rounds = -1;
  EXPECT_THROW(p.validate(), ParameterError);
}

}  // namespace
}  // namespace scout::optimum

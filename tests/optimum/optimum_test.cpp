#include "scout/optimum/optimum.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "scout/core/error.hpp"
#include "scout/core/seed_rules.hpp"
#include "scout/episode/episode.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/optimum/walk_replay.hpp"
#include "scout/planner/nearest_frontier.hpp"

namespace scout::optimum {
namespace {

OccupancyGrid randomMap(int size, std::uint64_t seed) {
  RandomRectanglesParams p;
  p.width = size;
  p.height = size;
  p.max_obstacle_size = std::max(2, size / 4);
  return generateRandomRectangles(p, seed);
}

// LB <= OPT <= UB on random small maps, the exact walk and the UB walk both
// replayed through the episode's scan.
TEST(Optimum, BracketHoldsOnSmallMaps) {
  int maps = 0;
  int solved = 0;
  int ub_optimal = 0;
  int lb_optimal = 0;
  for (const int radius : {1, 3}) {
    for (std::uint64_t seed = 1; seed <= 150; ++seed) {
      const int size = radius == 1 ? 6 + static_cast<int>(seed % 3)
                                   : 6 + static_cast<int>(seed % 5);  // 6..8, 6..10
      const OccupancyGrid truth = randomMap(size, seed);
      const std::optional<Cell> start = drawStartCell(truth, startCellSeed(seed));
      if (!start) continue;
      OptimumParams params;
      params.sensor = SensorModel(SensorShape::Square, radius);
      params.exact = true;
      params.exact_params.max_states = 200'000;
      params.upper.time_limit_s = 1;
      params.upper.perturbations = 20;
      const OptimumResult r = solveOptimum(truth, *start, params);
      if (!r.feasible) continue;
      ++maps;
      const CoverageProblem problem(truth, *start, params.sensor, params.connectivity);
      const WalkReplay ub_replay = replayWalk(problem, r.upper.walk);
      ASSERT_TRUE(ub_replay.complete) << "seed " << seed << " r " << radius;
      ASSERT_EQ(ub_replay.steps_to_done, r.upper.steps) << "seed " << seed << " r " << radius;
      ASSERT_LE(r.lower.steps, r.upper.steps) << "seed " << seed << " r " << radius;
      ASSERT_TRUE(r.exact.has_value());
      if (!r.exact->solved()) continue;
      ++solved;
      const WalkReplay exact_replay = replayWalk(problem, r.exact->walk);
      ASSERT_TRUE(exact_replay.complete) << "seed " << seed << " r " << radius;
      ASSERT_EQ(exact_replay.steps_to_done, r.exact->steps) << "seed " << seed << " r " << radius;
      ASSERT_LE(r.lower.steps, r.exact->steps) << "seed " << seed << " r " << radius;
      ASSERT_LE(r.exact->steps, r.upper.steps) << "seed " << seed << " r " << radius;
      ub_optimal += r.upper.steps == r.exact->steps;
      lb_optimal += r.lower.steps == r.exact->steps;
    }
  }
  std::cout << "[ optimum  ] " << maps << " maps, " << solved << " solved exactly; UB = OPT on "
            << ub_optimal << " (" << 100.0 * ub_optimal / std::max(solved, 1) << " %), LB = OPT on "
            << lb_optimal << " (" << 100.0 * lb_optimal / std::max(solved, 1) << " %)\n";
  RecordProperty("ub_equals_opt", ub_optimal);
  RecordProperty("solved", solved);
  EXPECT_GE(maps, 250);
  EXPECT_GE(solved, maps * 9 / 10);
  EXPECT_GE(ub_optimal, solved / 2);
}

// No online planner beats the lower bound: the nearest frontier on 30 x 30.
TEST(Optimum, LowerBoundIsBelowTheNearestFrontier) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    RandomRectanglesParams p;
    p.width = 30;
    p.height = 30;
    const OccupancyGrid truth = generateRandomRectangles(p, seed);
    const Cell start = drawStartCell(truth, startCellSeed(seed)).value();
    OptimumParams params;
    params.upper.time_limit_s = 2;
    params.upper.perturbations = 30;
    const OptimumResult r = solveOptimum(truth, start, params);
    ASSERT_TRUE(r.feasible);
    ASSERT_EQ(r.lower.lp.status, LpStatus::Optimal) << "seed " << seed;
    EpisodeParams ep;
    ep.sensor = params.sensor;
    NearestFrontierPlanner nearest(ep.connectivity);
    const EpisodeRecord record = runEpisode(truth, start, nearest, ep);
    ASSERT_TRUE(record.success()) << "seed " << seed;
    EXPECT_LE(r.lower.steps, record.steps) << "seed " << seed;
    EXPECT_LE(r.upper.steps, record.steps) << "seed " << seed;
    EXPECT_GT(r.lower.steps, 0);
    std::cout << "[ optimum  ] 30 x 30 seed " << seed << ": LB " << r.lower.steps << ", UB "
              << r.upper.steps << ", nearest frontier " << record.steps << '\n';
  }
}

TEST(Optimum, RefusesBadParameters) {
  const OccupancyGrid truth = randomMap(8, 1);
  const Cell start = drawStartCell(truth, startCellSeed(1)).value();
  OptimumParams params;
  params.done_unexplored = -1;
  try {
    solveOptimum(truth, start, params);
    FAIL() << "done_unexplored -1 accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "done_unexplored");
  }
  params = {};
  params.sensor.radius = 100;
  EXPECT_THROW(solveOptimum(truth, start, params), ParameterError);
  params = {};
  params.exact_params.max_states = -5;
  EXPECT_THROW(solveOptimum(truth, start, params), ParameterError);
  params = {};
  EXPECT_THROW(solveOptimum(truth, Cell{-1, 0}, params), ParameterError);
}

}  // namespace
}  // namespace scout::optimum

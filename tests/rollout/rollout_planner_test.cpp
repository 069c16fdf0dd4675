#include "scout/rollout/rollout_planner.hpp"

#include <gtest/gtest.h>

#include "scout/core/error.hpp"
#include "scout/episode/episode.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "support/ascii_grid.hpp"

namespace scout {
namespace {

TEST(HypothesiseMap, KeepsKnownCellsAndFillsTheRest) {
  const OccupancyGrid truth = testing::asciiGrid({
      "..........",
      ".####.....",
      "..........",
      "......##..",
      "..........",
  });
  Belief belief(10, 5);
  belief.scan(truth, Cell{1, 0}, Footprint(SensorModel{}));  // 7 x 7 around (1, 0)
  const OccupancyGrid free = hypothesiseMap(belief, "free", 1);
  const OccupancyGrid drawn = hypothesiseMap(belief, "rectangles", 1);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 10; ++x) {
      const Cell c{x, y};
      if (belief.explored(c)) {
        EXPECT_EQ(free(c), truth(c));
        EXPECT_EQ(drawn(c), truth(c));
      } else {
        EXPECT_EQ(free(c), CellState::Free);
      }
    }
  }
  EXPECT_EQ(hypothesiseMap(belief, "rectangles", 1), drawn);  // seeded
}

EpisodeRecord runRollout(int threads, const std::string& prior) {
  RandomRectanglesParams g;
  g.width = g.height = 20;
  const OccupancyGrid truth = generateRandomRectangles(g, 6);
  const Cell start = *drawStartCell(truth, startCellSeed(6));
  PlannerConfig config = defaultPlannerConfig("rollout");
  config.lookahead.samples = 2;
  config.lookahead.prior = prior;
  config.lookahead.threads = threads;
  RolloutPlanner planner(config, SensorModel{});
  EpisodeParams ep;
  ep.seed = 3;
  return runEpisode(truth, start, planner, ep);
}

TEST(RolloutPlanner, CompletesAndDoesNotDependOnThreads) {
  for (const char* prior : {"rectangles", "free"}) {
    const EpisodeRecord one = runRollout(1, prior);
    ASSERT_TRUE(one.success()) << prior;
    EXPECT_EQ(one.trajectory, runRollout(2, prior).trajectory) << prior;
  }
}

TEST(RolloutPlanner, RefusesBadParameters) {
  PlannerConfig config = defaultPlannerConfig("rollout");
  config.lookahead.prior = "rocks";
  EXPECT_THROW(RolloutPlanner(config, SensorModel{}), ParameterError);
  config = defaultPlannerConfig("rollout");
  config.lookahead.samples = 0;
  EXPECT_THROW(RolloutPlanner(config, SensorModel{}), ParameterError);
}

}  // namespace
}  // namespace scout

#include "scout/episode/stepper.hpp"

#include <gtest/gtest.h>

#include "scout/core/error.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "support/ascii_grid.hpp"

namespace scout {
namespace {

struct Case {
  const char* planner;
  ExecutionMode mode;
  Connectivity connectivity;
  std::int64_t max_steps;
};

class StepperMatchesRunEpisode : public ::testing::TestWithParam<Case> {};

// Following the planner's own choice at every decision is runEpisode.
TEST_P(StepperMatchesRunEpisode, SameRecord) {
  const Case c = GetParam();
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    RandomRectanglesParams map;
    map.width = map.height = 30;
    const OccupancyGrid truth = generateRandomRectangles(map, seed);
    const Cell start = *drawStartCell(truth, seed);
    EpisodeParams params;
    params.mode = c.mode;
    params.connectivity = c.connectivity;
    params.max_steps = c.max_steps;
    params.seed = seed;
    PlannerConfig config = defaultPlannerConfig(c.planner);
    config.frontier.evaluator.connectivity = c.connectivity;
    auto reference_planner = makePlanner(config, params.sensor);
    const EpisodeRecord expected = runEpisode(truth, start, *reference_planner, params);

    auto planner = makePlanner(config, params.sensor);
    EpisodeStepper stepper(truth, start, *planner, params);
    while (!stepper.done()) {
      const Decision& d = stepper.decide();
      if (stepper.done()) break;
      stepper.follow(static_cast<std::size_t>(d.chosen));
    }
    const EpisodeRecord& got = stepper.record();
    EXPECT_EQ(got.trajectory, expected.trajectory) << c.planner << " seed " << seed;
    EXPECT_EQ(got.covered, expected.covered);
    EXPECT_EQ(got.steps, expected.steps);
    EXPECT_EQ(got.decisions, expected.decisions);
    EXPECT_EQ(got.replans, expected.replans);
    EXPECT_EQ(got.fallbacks, expected.fallbacks);
    EXPECT_EQ(got.expansions, expected.expansions);
    EXPECT_EQ(got.steps_to, expected.steps_to);
    EXPECT_EQ(got.status, expected.status);
    EXPECT_EQ(got.failure, expected.failure);
    EXPECT_EQ(stepper.capped(), c.max_steps != 0 && !expected.success());
  }
}

INSTANTIATE_TEST_SUITE_P(
    Planners, StepperMatchesRunEpisode,
    ::testing::Values(Case{"paper", ExecutionMode::FollowPath, Connectivity::Four, 0},
                      Case{"cost-utility", ExecutionMode::RecedingHorizon, Connectivity::Four, 0},
                      Case{"max-gain", ExecutionMode::FollowPath, Connectivity::Eight, 0},
                      Case{"nearest", ExecutionMode::FollowPath, Connectivity::Four, 0},
                      Case{"paper", ExecutionMode::FollowPath, Connectivity::Four, 37}));

TEST(Stepper, GoToWalksToATargetAndRefusesImpossibleOnes) {
  const OccupancyGrid truth = testing::asciiGrid({
      "..........",
      "..........",
      "....#.....",
      "..........",
  });
  auto planner = makePlanner(defaultPlannerConfig("cost-utility"), SensorModel{});
  EpisodeParams params;
  params.sensor.radius = 1;
  EpisodeStepper stepper(truth, {0, 0}, *planner, params);
  EXPECT_EQ(stepper.goTo({0, 0}), -1);   // the agent's own cell
  EXPECT_EQ(stepper.goTo({20, 0}), -1);  // outside the map
  EXPECT_EQ(stepper.goTo({3, 0}), 3);
  EXPECT_EQ(stepper.agent(), (Cell{3, 0}));
  EXPECT_EQ(stepper.goTo({3, 1}), 1);
  EXPECT_EQ(stepper.goTo({4, 2}), -1);  // now seen: known occupied
  EXPECT_EQ(stepper.goTo({9, 3}), 8);   // 6 right, 2 down
  EXPECT_EQ(stepper.agent(), (Cell{9, 3}));
  EXPECT_EQ(stepper.record().trajectory.size(), 13U);
}

TEST(Stepper, FollowRefusesABadIndexAndActingWithoutADecision) {
  const OccupancyGrid truth = testing::asciiGrid({"........", "........", "........"});
  auto planner = makePlanner(defaultPlannerConfig("paper"), SensorModel{});
  EpisodeParams params;
  params.sensor.radius = 1;
  EpisodeStepper stepper(truth, {0, 0}, *planner, params);
  EXPECT_THROW(stepper.follow(0), Error);
  const Decision& d = stepper.decide();
  EXPECT_THROW(stepper.follow(d.candidates.size()), ParameterError);
  EXPECT_GT(stepper.follow(0), 0);
}

}  // namespace
}  // namespace scout

#include "scout/episode/episode.hpp"

#include <gtest/gtest.h>

#include "scout/core/error.hpp"
#include "scout/episode/replay.hpp"
#include "scout/grid/maze_generator.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/rooms_generator.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/planner/planner_registry.hpp"
#include "support/ascii_grid.hpp"

namespace scout {
namespace {

OccupancyGrid mapFor(int family, std::uint64_t seed) {
  switch (family) {
    case 0: {
      RandomRectanglesParams p;
      p.width = p.height = 40;
      return generateRandomRectangles(p, seed);
    }
    case 1: {
      RoomsParams p;
      p.width = 40;
      p.height = 36;
      return generateRooms(p, seed);
    }
    default: {
      MazeParams p;
      p.width = p.height = 31;
      p.loop_fraction = 0.1;
      return generateMaze(p, seed);
    }
  }
}

void expectValidEpisode(const OccupancyGrid& truth, const EpisodeRecord& r,
                        Connectivity connectivity) {
  ASSERT_TRUE(r.success()) << r.failure;
  EXPECT_EQ(r.coverage(), 1.0);
  ASSERT_EQ(static_cast<std::size_t>(r.steps) + 1, r.trajectory.size());
  ASSERT_EQ(r.covered.size(), r.trajectory.size());
  for (std::size_t i = 1; i < r.trajectory.size(); ++i) {
    const Cell a = r.trajectory[i - 1];
    const Cell b = r.trajectory[i];
    const int dx = std::abs(a.x - b.x);
    const int dy = std::abs(a.y - b.y);
    ASSERT_EQ(truth(b), CellState::Free) << "step " << i;
    if (connectivity == Connectivity::Four) {
      ASSERT_EQ(dx + dy, 1) << "step " << i;
    } else {
      ASSERT_TRUE(dx <= 1 && dy <= 1 && dx + dy >= 1) << "step " << i;
      if (dx == 1 && dy == 1) {  // no corner cutting
        ASSERT_EQ(truth(Cell{b.x, a.y}), CellState::Free);
        ASSERT_EQ(truth(Cell{a.x, b.y}), CellState::Free);
      }
    }
    ASSERT_GE(r.covered[i], r.covered[i - 1]);
  }
  EXPECT_EQ(r.covered.back(), r.coverable);
  EXPECT_EQ(r.steps_to[3], r.steps);
  for (std::size_t m = 1; m < r.steps_to.size(); ++m) EXPECT_LE(r.steps_to[m - 1], r.steps_to[m]);
}

class EveryPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPlanner, CoversRandomAndStructuredMaps) {
  for (int family = 0; family < 3; ++family) {
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
      const OccupancyGrid truth = mapFor(family, seed);
      const Cell start = *drawStartCell(truth, seed);
      for (Connectivity conn : {Connectivity::Four, Connectivity::Eight}) {
        PlannerConfig config = defaultPlannerConfig(GetParam());
        config.frontier.evaluator.connectivity = conn;
        EpisodeParams ep;
        ep.connectivity = conn;
        ep.seed = seed;
        // Pure information gain ignores travel cost, so replanning every step lets
        // it swing between equally good points for ever (the step cap ends such
        // an episode as failed); it is tested with whole paths only.
        const bool receding = seed % 2 == 1 && GetParam() != "max-gain";
        ep.mode = receding ? ExecutionMode::RecedingHorizon : ExecutionMode::FollowPath;
        auto planner = makePlanner(config, ep.sensor);
        const EpisodeRecord r = runEpisode(truth, start, *planner, ep);
        SCOPED_TRACE("family " + std::to_string(family) + " seed " + std::to_string(seed));
        expectValidEpisode(truth, r, conn);
        if (::testing::Test::HasFatalFailure()) return;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Planners, EveryPlanner,
                         ::testing::Values("paper", "cost-utility", "max-gain", "nearest"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string s = param_info.param;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

TEST(Episode, SameSeedSameStepsDifferentSeedUsuallyDifferent) {
  RandomRectanglesParams p;  // a sparse map: long frontiers, so sampling draws at random
  p.density_min = p.density_max = 0.15;
  const OccupancyGrid truth = generateRandomRectangles(p, 3);
  const Cell start = *drawStartCell(truth, 3);
  const auto run = [&](std::uint64_t seed) {
    // At 1:1 the N - k randomly drawn far points often win, so the draw shows
    // in the trajectory (at 1:15 the nearest k nearly always win).
    PlannerConfig config = defaultPlannerConfig("cost-utility");
    config.frontier.evaluator.weights.beta = 1;
    auto planner = makePlanner(config, SensorModel{});
    EpisodeParams ep;
    ep.seed = seed;
    return runEpisode(truth, start, *planner, ep);
  };
  const EpisodeRecord a = run(5);
  const EpisodeRecord b = run(5);
  EXPECT_EQ(a.trajectory, b.trajectory);
  EXPECT_EQ(a.decisions, b.decisions);
  bool differs = false;
  for (std::uint64_t s = 6; s < 12 && !differs; ++s) differs = run(s).trajectory != a.trajectory;
  EXPECT_TRUE(differs) << "frontier sampling should make seeds matter";
}

TEST(Episode, ReplansWhenThePathRunsIntoAnObstacle) {
  // Unknown is planned as free: with r = 1 and no path cost the agent often
  // plans through walls it has not seen yet, and must replan when it sees them.
  RandomRectanglesParams p;
  p.density_min = p.density_max = 0.35;
  std::int64_t replans = 0;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const OccupancyGrid truth = generateRandomRectangles(p, seed);
    EpisodeParams ep;
    ep.sensor.radius = 1;
    auto planner = makePlanner(defaultPlannerConfig("max-gain"), ep.sensor);
    const EpisodeRecord r = runEpisode(truth, *drawStartCell(truth, seed), *planner, ep);
    EXPECT_TRUE(r.success());
    replans += r.replans;
  }
  EXPECT_GT(replans, 0);
}

TEST(Episode, StepCapMarksTheEpisodeFailed) {
  const OccupancyGrid truth(40, 40, CellState::Free);
  EpisodeParams ep;
  ep.max_steps = 10;
  auto planner = makePlanner(defaultPlannerConfig("paper"), ep.sensor);
  const EpisodeRecord r = runEpisode(truth, Cell{0, 0}, *planner, ep);
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.steps, 10);
  EXPECT_EQ(r.status, EpisodeStatus::StepCap);
  EXPECT_EQ(r.failure, "step cap of 10 reached");
  EXPECT_LT(r.coverage(), 1.0);
}

TEST(Episode, AlreadyCoveredNeedsNoStep) {
  const OccupancyGrid truth(3, 3, CellState::Free);
  auto planner = makePlanner(defaultPlannerConfig("paper"), SensorModel{});
  const EpisodeRecord r = runEpisode(truth, Cell{1, 1}, *planner, EpisodeParams{});
  EXPECT_TRUE(r.success());
  EXPECT_EQ(r.steps, 0);
  EXPECT_EQ(r.decisions, 0);
}

TEST(Episode, RejectsBadStartAndParameters) {
  const auto truth = testing::asciiGrid({"#...", "...."});
  auto planner = makePlanner(defaultPlannerConfig("paper"), SensorModel{});
  try {
    runEpisode(truth, Cell{0, 0}, *planner, EpisodeParams{});
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "start");
    EXPECT_NE(std::string(e.what()).find("obstacle"), std::string::npos);
  }
  EXPECT_THROW(runEpisode(truth, Cell{9, 0}, *planner, EpisodeParams{}), ParameterError);
  EpisodeParams bad;
  bad.sensor.radius = 0;
  EXPECT_THROW(runEpisode(truth, Cell{1, 0}, *planner, bad), ParameterError);
  EXPECT_THROW(defaultPlannerConfig("astar-magic"), ParameterError);
  PlannerConfig config = defaultPlannerConfig("paper");
  config.frontier.sampling = {5, 8};
  EXPECT_THROW(makePlanner(config, SensorModel{}), ParameterError);
}

}  // namespace
}  // namespace scout

namespace scout {
namespace {

TEST(EpisodeReplay, RebuildsTheCoverageCurve) {
  RandomRectanglesParams p;
  const OccupancyGrid truth = generateRandomRectangles(p, 8);
  const Cell start = *drawStartCell(truth, 8);
  auto planner = makePlanner(defaultPlannerConfig("paper"), SensorModel{});
  const EpisodeRecord r = runEpisode(truth, start, *planner, EpisodeParams{});
  const CoverageTarget target = coverageTarget(truth, start, Connectivity::Four);
  EpisodeReplay replay(truth, r.trajectory, SensorModel{});
  for (std::int64_t s = 0; s <= r.steps; s += 7) {
    replay.advanceTo(s);
    ASSERT_EQ(coveredCount(replay.belief().mask(), target), r.covered[static_cast<std::size_t>(s)]);
    ASSERT_EQ(replay.agent(), r.trajectory[static_cast<std::size_t>(s)]);
  }
  replay.advanceTo(r.steps + 100);
  EXPECT_EQ(replay.step(), r.steps);
  EXPECT_EQ(coveredCount(replay.belief().mask(), target), r.coverable);
}

}  // namespace
}  // namespace scout

#include "scout/episode/episode.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scout/core/error.hpp"
#include "scout/episode/replay.hpp"
#include "scout/grid/maze_generator.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/rooms_generator.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "support/ascii_grid.hpp"
#include "support/window_model.hpp"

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

// `complete`: the episode must cover C; else it may end without a reachable
// frontier after covering at least 99 % of it.
void expectValidEpisode(const OccupancyGrid& truth, const EpisodeRecord& r,
                        Connectivity connectivity, bool complete = true) {
  if (complete) {
    ASSERT_TRUE(r.success()) << r.failure;
    EXPECT_EQ(r.coverage(), 1.0);
  } else {
    ASSERT_TRUE(r.success() || r.status == EpisodeStatus::NoReachableFrontier) << r.failure;
    EXPECT_GE(r.coverage(), 0.99);
  }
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
  if (!complete) return;
  EXPECT_EQ(r.covered.back(), r.coverable);
  EXPECT_EQ(r.steps_to[3], r.steps);
  for (std::size_t m = 1; m < r.steps_to.size(); ++m) EXPECT_LE(r.steps_to[m - 1], r.steps_to[m]);
}

class EveryPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPlanner, CoversRandomAndStructuredMaps) {
  const PlannerTraits& traits = plannerTraits(GetParam());
  // The look-ahead planners simulate episodes per candidate: one seed, and
  // rollouts cut at 30 steps.
  const std::uint64_t seeds = traits.kind == PlannerKind::Lookahead ? 1 : 8;
  testing::WindowModel model;  // stands in for a cost-to-go model where one is needed
  for (int family = 0; family < 3; ++family) {
    for (std::uint64_t seed = 0; seed < seeds; ++seed) {
      const OccupancyGrid truth = mapFor(family, seed);
      const Cell start = *drawStartCell(truth, seed);
      for (Connectivity conn : {Connectivity::Four, Connectivity::Eight}) {
        PlannerConfig config = defaultPlannerConfig(GetParam());
        config.frontier.evaluator.connectivity = conn;
        // explore_lite drops frontier clusters under its minimum size, and
        // stops when only such are left: every cluster kept, it covers C.
        config.explore_lite.min_frontier_size = 0;
        config.lookahead.horizon = 30;
        config.lookahead.samples = 2;
        EpisodeParams ep;
        ep.connectivity = conn;
        ep.seed = seed;
        // A score without a real travel cost (pure information gain; the
        // window model in H3; explore_lite's potential scale of 1e-3 against a
        // gain of 1) lets replanning every step swing between equally good
        // points for ever (the step cap ends such an episode as failed); such
        // planners are tested with whole paths only.
        const bool travel_cost = traits.params == PlannerParamBlock::None ||
                                 (traits.params == PlannerParamBlock::Frontier &&
                                  config.frontier.evaluator.weights.beta > 0);
        const bool receding = seed % 2 == 1 && travel_cost;
        ep.mode = receding ? ExecutionMode::RecedingHorizon : ExecutionMode::FollowPath;
        PlannerResources resources;
        resources.truth = &truth;
        if (traits.model == PlannerModel::CostToGo) resources.h3 = &model;
        auto planner = makePlanner(config, ep.sensor, resources);
        const EpisodeRecord r = runEpisode(truth, start, *planner, ep);
        SCOPED_TRACE("family " + std::to_string(family) + " seed " + std::to_string(seed));
        // explore_lite's goals are free cells next to its clusters of unknown
        // cells (planner/explore_lite.hpp): a last cell of C may have none.
        expectValidEpisode(truth, r, conn, traits.params != PlannerParamBlock::ExploreLite);
        if (::testing::Test::HasFatalFailure()) return;
      }
    }
  }
}

// Every planner of the table.
INSTANTIATE_TEST_SUITE_P(Planners, EveryPlanner, ::testing::ValuesIn(plannerNames()),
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

// Walks a path drawn by hand, one cell per decision, then offers nothing.
class ScriptedPlanner final : public Planner {
 public:
  explicit ScriptedPlanner(std::vector<Cell> path) : path_(std::move(path)) {}
  [[nodiscard]] std::string name() const override { return "scripted"; }
  void decide(const PlanningContext& context, Decision& out) override {
    out.clear();
    out.candidates.clear();
    if (next_ >= path_.size()) return;
    Candidate c;
    c.point = path_[next_++];
    c.reachable = true;
    c.path = {c.point};
    EXPECT_LE(std::abs(c.point.x - context.agent.x) + std::abs(c.point.y - context.agent.y), 2);
    out.candidates.push_back(c);
    out.chosen = 0;
  }

 private:
  std::vector<Cell> path_;
  std::size_t next_ = 0;
};

TEST(Episode, TravelCountsOneAStraightStepAndRootTwoADiagonalOne) {
  const OccupancyGrid truth(30, 30, CellState::Free);
  EpisodeParams ep;
  ep.connectivity = Connectivity::Eight;
  ep.sensor.radius = 1;
  // Two diagonal steps, three straight ones, one more diagonal.
  ScriptedPlanner planner({{2, 2}, {3, 3}, {4, 3}, {5, 3}, {5, 4}, {6, 5}});
  const EpisodeRecord r = runEpisode(truth, Cell{1, 1}, planner, ep);
  EXPECT_EQ(r.status, EpisodeStatus::NoReachableFrontier);  // the script ran out
  EXPECT_EQ(r.steps, 6);
  EXPECT_EQ(r.diagonal_steps, 3);
  EXPECT_DOUBLE_EQ(r.travel(), 3 + 3 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(travelDistance(10, 0), 10.0);
}

TEST(Episode, EndsWhenAtMostTheGivenFreeCellsOfCAreUnexplored) {
  // A corridor of 18 free cells; with r = 1 the scan at column x explores up
  // to column x + 1, so after k steps east 16 - k free cells are unexplored.
  const auto truth = testing::asciiGrid({
      "####################",
      "#..................#",
      "####################",
  });
  std::vector<Cell> east;
  for (int x = 2; x <= 18; ++x) east.push_back(Cell{x, 1});
  EpisodeParams ep;
  ep.sensor.radius = 1;
  ep.done_unexplored = 5;
  ScriptedPlanner early(east);
  const EpisodeRecord r = runEpisode(truth, Cell{1, 1}, early, ep);
  EXPECT_TRUE(r.success()) << r.failure;
  EXPECT_EQ(r.steps, 11);  // 16 - 11 = 5 left
  EXPECT_EQ(r.trajectory.back(), (Cell{12, 1}));
  EXPECT_LT(r.coverage(), 1.0);
  // The paper's rule: every cell of C, the far wall included (seen from x = 18).
  ep.done_unexplored = 0;
  ScriptedPlanner full(east);
  const EpisodeRecord all = runEpisode(truth, Cell{1, 1}, full, ep);
  EXPECT_TRUE(all.success());
  EXPECT_EQ(all.steps, 17);
  EXPECT_EQ(all.coverage(), 1.0);
  // More unexplored cells allowed than there are: done at the start.
  ep.done_unexplored = 100;
  ScriptedPlanner none(east);
  EXPECT_EQ(runEpisode(truth, Cell{1, 1}, none, ep).steps, 0);
  ep.done_unexplored = -1;
  ScriptedPlanner bad(east);
  EXPECT_THROW(runEpisode(truth, Cell{1, 1}, bad, ep), ParameterError);
}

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

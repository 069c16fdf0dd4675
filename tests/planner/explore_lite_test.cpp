// The "explore-lite" planner (explore_lite.hpp): its defaults, the cost of
// each cluster, the size filter and the winner against hand computations on
// hand-drawn beliefs, and whole episodes.
#include "scout/planner/explore_lite.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scout/core/error.hpp"
#include "scout/episode/episode.hpp"
#include "scout/grid/motion.hpp"
#include "scout/grid/rooms_generator.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/planner/planner_config_json.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "scout/world/coverage.hpp"
#include "support/ascii_belief.hpp"

namespace scout {
namespace {

using testing::asciiBelief;
using testing::asciiGrid;
using testing::findMark;

// The room of support/ascii_belief.hpp (kFrontierRoom).
const std::initializer_list<std::string>& kRoom = testing::kFrontierRoom;
// The same with a top edge of 10 cells (x = 1 .. 10), as long as the left one.
const std::initializer_list<std::string> kEvenRoom = {
    "#??????????###",  //
    "#............#",  //
    "#............#",  //
    "?............#",  //
    "?............#",  //
    "?............#",  //
    "?............#",  //
    "?............#",  //
    "?.A..........#",  //
    "?............#",  //
    "?............#",  //
    "?............#",  //
    "?............#",  //
    "#####??#######",  //
};

Decision decide(const std::initializer_list<std::string>& rows, const ExploreLiteParams& params,
                Connectivity connectivity = Connectivity::Four) {
  const Belief belief = asciiBelief(rows);
  Rng rng(1);
  ExploreLitePlanner planner(params, connectivity);
  return planner.decide(PlanningContext{belief, findMark(rows, 'A'), rng});
}

TEST(ExploreLiteParams, DefaultsAreExploreLitesAndValidateNamesTheParameter) {
  const ExploreLiteParams p;
  EXPECT_EQ(p.potential_scale, 1e-3);
  EXPECT_EQ(p.gain_scale, 1.0);
  EXPECT_EQ(p.min_frontier_size, 0.5);
  EXPECT_EQ(p.resolution, 0.05);
  EXPECT_NO_THROW(p.validate());
  const auto nameOfError = [](ExploreLiteParams q) -> std::string {
    try {
      q.validate();
    } catch (const ParameterError& e) {
      return e.name();
    }
    return "";
  };
  ExploreLiteParams q;
  q.potential_scale = -1;
  EXPECT_EQ(nameOfError(q), "potential_scale");
  q = {};
  q.gain_scale = std::nan("");
  EXPECT_EQ(nameOfError(q), "gain_scale");
  q = {};
  q.min_frontier_size = -0.1;
  EXPECT_EQ(nameOfError(q), "min_frontier_size");
  q = {};
  q.resolution = 0;
  EXPECT_EQ(nameOfError(q), "resolution");
  EXPECT_THROW(ExploreLitePlanner(q, Connectivity::Four), ParameterError);
  try {
    q.validate();
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("[1e-06, 1000]"), std::string::npos) << e.what();
  }
}

TEST(ExploreLite, SizeFilterAtTheDefaults) {
  // size * 0.05 m >= 0.5 m: 10 cells are kept, 9 are dropped.
  const ExploreLiteParams p;
  EXPECT_TRUE(keepsCluster(p, 10));
  EXPECT_TRUE(keepsCluster(p, 11));
  EXPECT_FALSE(keepsCluster(p, 9));
  EXPECT_FALSE(keepsCluster(p, 1));
  ExploreLiteParams coarse;
  coarse.resolution = 0.25;  // 2 cells make 0.5 m
  EXPECT_TRUE(keepsCluster(coarse, 2));
  EXPECT_FALSE(keepsCluster(coarse, 1));
  ExploreLiteParams all;
  all.min_frontier_size = 0;
  EXPECT_TRUE(keepsCluster(all, 1));
}

TEST(ExploreLite, CostOfEachClusterAtTheDefaults) {
  // cost = 1e-3 * (d * 0.05 m) * 0.05 - 1 * size * 0.05 [m].
  const ExploreLiteParams p;
  FrontierCluster k;
  k.cells.assign(11, Cell{});
  k.min_distance = 8;
  EXPECT_NEAR(exploreLiteCost(p, k), 2e-5 - 0.55, 1e-15);
  k.cells.assign(10, Cell{});
  k.min_distance = 2;
  EXPECT_NEAR(exploreLiteCost(p, k), 5e-6 - 0.5, 1e-15);
  // One more frontier cell outweighs 20000 cells of distance.
  FrontierCluster near = k;
  FrontierCluster far = k;
  far.cells.push_back(Cell{});
  near.min_distance = 0;
  far.min_distance = 19999;
  EXPECT_LT(exploreLiteCost(p, far), exploreLiteCost(p, near));
}

TEST(ExploreLite, TheLargerClusterWinsAtTheDefaults) {
  const Decision d = decide(kRoom, ExploreLiteParams{});
  // Every cluster's cells are in the frontier, the 2-cell gap's too.
  EXPECT_EQ(d.frontier.size(), 11u + 10u + 2u);
  // The gap (2 * 0.05 m < 0.5 m) is dropped: two candidates, in the order
  // the flood met their clusters (the left edge first).
  ASSERT_EQ(d.candidates.size(), 2u);
  ASSERT_EQ(d.sampled.size(), 2u);
  const Candidate& left = d.candidates[0];
  const Candidate& top = d.candidates[1];
  // Left edge: centroid (0, 7.5); (1, 7) and (1, 8) are as near, (1, 7) is
  // earlier in row-major order. Path from (2, 8): 2 steps.
  EXPECT_EQ(left.point, (Cell{1, 7}));
  EXPECT_TRUE(left.reachable);
  EXPECT_EQ(left.h2, 2);
  EXPECT_EQ(left.path.size(), 2u);
  EXPECT_EQ(left.path.back(), left.point);
  EXPECT_NEAR(left.score, -(5e-6 - 0.5), 1e-15);
  // Top edge: centroid (6, 0), so (6, 1); 4 + 7 = 11 steps.
  EXPECT_EQ(top.point, (Cell{6, 1}));
  EXPECT_EQ(top.h2, 11);
  EXPECT_EQ(top.path.size(), 11u);
  EXPECT_NEAR(top.score, -(2e-5 - 0.55), 1e-15);
  EXPECT_EQ(d.sampled, (std::vector<Cell>{{1, 7}, {6, 1}}));
  // 11 cells beat 10, however much nearer the 10 are.
  EXPECT_EQ(d.chosen, 1);
  EXPECT_EQ(d.best()->point, (Cell{6, 1}));
  EXPECT_FALSE(d.fallback);
  EXPECT_FALSE(d.exhaustive);
}

TEST(ExploreLite, DistanceBreaksEqualSizes) {
  // 10 cells each: the left edge (2 cells away) beats the top (8 cells away).
  const Decision d = decide(kEvenRoom, ExploreLiteParams{});
  ASSERT_EQ(d.candidates.size(), 2u);
  EXPECT_NEAR(d.candidates[0].score, -(5e-6 - 0.5), 1e-15);
  EXPECT_NEAR(d.candidates[1].score, -(2e-5 - 0.5), 1e-15);
  EXPECT_EQ(d.candidates[1].point, (Cell{5, 1}));  // centroid (5.5, 0): (5, 1) before (6, 1)
  EXPECT_EQ(d.chosen, 0);
}

TEST(ExploreLite, TheScalesEnterAsExploreLiteHasThem) {
  // potential_scale 1000: top 1000 * 0.4 * 0.05 - 0.55 = 19.45, left
  // 1000 * 0.1 * 0.05 - 0.5 = 4.5: the nearer left edge wins.
  ExploreLiteParams p;
  p.potential_scale = 1000;
  Decision d = decide(kRoom, p);
  ASSERT_EQ(d.candidates.size(), 2u);
  EXPECT_NEAR(d.candidates[0].score, -4.5, 1e-12);
  EXPECT_NEAR(d.candidates[1].score, -19.45, 1e-12);
  EXPECT_EQ(d.chosen, 0);
  // No size threshold: the gap is a candidate too, goal (5, 12) of (5, 12)
  // and (6, 12) (as near its centroid (5.5, 13)), 3 + 4 = 7 steps.
  p = {};
  p.min_frontier_size = 0;
  d = decide(kRoom, p);
  ASSERT_EQ(d.candidates.size(), 3u);
  const Candidate* gap = nullptr;
  for (const Candidate& c : d.candidates) {
    if (c.point == Cell{5, 12}) gap = &c;
  }
  ASSERT_NE(gap, nullptr);
  EXPECT_EQ(gap->h2, 7);
  EXPECT_NEAR(gap->score, -(1e-3 * std::sqrt(34.0) * 0.05 * 0.05 - 2 * 0.05), 1e-15);
  EXPECT_EQ(d.best()->point, (Cell{6, 1}));
  // At 0.25 m per cell the gap makes 0.5 m and is kept; the distance term
  // grows with the resolution squared: top 1e-3 * 2 * 0.25 - 2.75.
  p = {};
  p.resolution = 0.25;
  d = decide(kRoom, p);
  ASSERT_EQ(d.candidates.size(), 3u);
  EXPECT_NEAR(d.best()->score, -(1e-3 * 8 * 0.25 * 0.25 - 11 * 0.25), 1e-12);
  // gain_scale 0 with potential_scale 1e-3: the nearest cluster wins.
  p = {};
  p.gain_scale = 0;
  d = decide(kRoom, p);
  EXPECT_EQ(d.best()->point, (Cell{1, 7}));
}

TEST(ExploreLite, EightConnectedPathsAreOctile) {
  const Decision d = decide(kRoom, ExploreLiteParams{}, Connectivity::Eight);
  ASSERT_EQ(d.candidates.size(), 2u);
  // (2, 8) to (6, 1): 4 diagonal and 3 straight steps.
  EXPECT_NEAR(d.candidates[1].h2, 4 * std::sqrt(2.0) + 3, 1e-12);
  EXPECT_EQ(d.chosen, 1);
}

TEST(ExploreLite, ClustersTheAgentAlreadyStandsAtAreSkipped) {
  // The one cluster, (3, 0), can only be approached from the agent's cell.
  const std::initializer_list<std::string> rows = {
      "###?###",  //
      "#..A..#",  //
      "#######",  //
  };
  ExploreLiteParams p;
  p.min_frontier_size = 0;
  const Decision d = decide(rows, p);
  EXPECT_EQ(d.frontier, (std::vector<Cell>{{3, 0}}));
  EXPECT_TRUE(d.candidates.empty());
  EXPECT_EQ(d.chosen, -1);
  EXPECT_EQ(d.best(), nullptr);
}

TEST(ExploreLite, RegisteredAsAClassicPlanner) {
  const PlannerConfig c = defaultPlannerConfig("explore-lite");
  EXPECT_EQ(plannerKind("explore-lite"), PlannerKind::Classic);
  EXPECT_FALSE(c.usesFrontierParams());
  EXPECT_FALSE(c.needsModel());
  EXPECT_FALSE(c.isLookahead());
  const auto planner = makePlanner(c, SensorModel{});
  EXPECT_EQ(planner->name(), "explore-lite");
  EXPECT_EQ(plannerConfigJson(c).dump(),
            R"({"name":"explore-lite","potential_scale":0.001,"gain_scale":1.0,)"
            R"("min_frontier_size":0.5,"resolution":0.05})");
  PlannerConfig bad = c;
  bad.explore_lite.min_frontier_size = -1;
  EXPECT_THROW(bad.validate(), ParameterError);
  // As a rollout base policy its parameters are part of the look-ahead's.
  PlannerConfig bound = defaultPlannerConfig("bound");
  bound.lookahead.base = "explore-lite";
  EXPECT_NO_THROW(bound.validate());
  EXPECT_EQ(plannerConfigJson(bound)["lookahead"].dump(),
            R"({"base":"explore-lite","horizon":0,"seeds":1,"potential_scale":0.001,)"
            R"("gain_scale":1.0,"min_frontier_size":0.5,"resolution":0.05})");
}

// Keeps the belief and the agent of an episode's end.
struct EndObserver final : EpisodeObserver {
  Belief belief;
  Cell agent;
  void onEnd(const Belief& b, Cell a, const EpisodeRecord& /*record*/) override {
    belief = b;
    agent = a;
  }
};

EpisodeRecord runWith(const OccupancyGrid& truth, Cell start, const ExploreLiteParams& params,
                      Connectivity connectivity = Connectivity::Four, int radius = 3,
                      EpisodeObserver* observer = nullptr) {
  PlannerConfig config = defaultPlannerConfig("explore-lite");
  config.explore_lite = params;
  config.frontier.evaluator.connectivity = connectivity;
  EpisodeParams ep;
  ep.connectivity = connectivity;
  ep.sensor.radius = radius;
  auto planner = makePlanner(config, ep.sensor);
  return runEpisode(truth, start, *planner, ep, observer);
}

// A hall 24 wide and 12 high. A sensor of radius 8 sees its whole height, so
// the frontier ahead is a column of 12 cells until the last scan; with the
// paper's radius 3 (7 x 7) the corners left behind are shorter than 10 cells
// and explore_lite stops before they are seen.
const std::initializer_list<std::string> kHall = {
    "##########################",  //
    "#........................#",  //
    "#........................#",  //
    "#........................#",  //
    "#........................#",  //
    "#........................#",  //
    "#....S...................#",  //
    "#........................#",  //
    "#........................#",  //
    "#........................#",  //
    "#........................#",  //
    "#........................#",  //
    "#........................#",  //
    "##########################",  //
};

TEST(ExploreLiteEpisode, ExploresAnOpenHallCompletelyAtTheDefaults) {
  const OccupancyGrid truth = asciiGrid(kHall);
  const Cell start = findMark(kHall, 'S');
  for (Connectivity conn : {Connectivity::Four, Connectivity::Eight}) {
    const EpisodeRecord r = runWith(truth, start, ExploreLiteParams{}, conn, 8);
    EXPECT_TRUE(r.success()) << r.failure;
    EXPECT_EQ(r.coverage(), 1.0);
    // Two decisions: to (13, 6) beside the centroid (14, 6.5) of the first
    // 12-cell column, 8 steps; then towards (21, 6) beside the next column
    // (22, 1 .. 12), until the last wall comes into sight from (17, 6).
    EXPECT_EQ(r.decisions, 2);
    EXPECT_EQ(r.steps, 8 + 4);
    EXPECT_EQ(r.trajectory.back(), (Cell{17, 6}));
  }
  const EpisodeRecord small = runWith(truth, start, ExploreLiteParams{});
  EXPECT_EQ(small.status, EpisodeStatus::NoReachableFrontier);
}

// The hall with a 1-wide dead end below: its frontier is 1 cell long.
const std::initializer_list<std::string> kHallWithDeadEnd = {
    "##########################",  //
    "#........................#",  //
    "#........................#",  //
    "#........................#",  //
    "#........................#",  //
    "#........................#",  //
    "#....S...................#",  //
    "#........................#",  //
    "#........................#",  //
    "#........................#",  //
    "#........................#",  //
    "#........................#",  //
    "#........................#",  //
    "###################.######",  //
    "###################.######",  //
    "###################.######",  //
    "###################.######",  //
    "###################.######",  //
    "###################.######",  //
    "##########################",  //
};

TEST(ExploreLiteEpisode, StopsWhereOnlySmallFrontiersAreLeft) {
  const OccupancyGrid truth = asciiGrid(kHallWithDeadEnd);
  const Cell start = findMark(kHallWithDeadEnd, 'S');
  // At the defaults the dead end's 1-cell frontier is dropped, and
  // explore_lite stops with it unexplored.
  const EpisodeRecord stopped = runWith(truth, start, ExploreLiteParams{});
  EXPECT_EQ(stopped.status, EpisodeStatus::NoReachableFrontier);
  EXPECT_LT(stopped.coverage(), 1.0);
  // Keeping every cluster, it is explored too.
  ExploreLiteParams all;
  all.min_frontier_size = 0;
  const EpisodeRecord done = runWith(truth, start, all);
  EXPECT_TRUE(done.success()) << done.failure;
  EXPECT_GT(done.steps, stopped.steps);
}

TEST(ExploreLiteEpisode, KeepingEveryClusterItEndsWithNoFrontierLeft) {
  // With min_frontier_size 0 an episode ends when no frontier cell (unknown,
  // a free 4-neighbour) touches the free space reached. The cells of C it
  // can leave unexplored are those with no free 4-neighbour (wall corners
  // that touch the free space only diagonally): explore_lite never looks for
  // them.
  ExploreLiteParams all;
  all.min_frontier_size = 0;
  int complete = 0;
  int episodes = 0;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    RoomsParams p;
    p.width = 40;
    p.height = 36;
    const OccupancyGrid truth = generateRooms(p, seed);
    const Cell start = *drawStartCell(truth, seed);
    for (Connectivity conn : {Connectivity::Four, Connectivity::Eight}) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      EndObserver end;
      const EpisodeRecord r = runWith(truth, start, all, conn, 3, &end);
      ++episodes;
      complete += r.success();
      ASSERT_TRUE(r.success() || r.status == EpisodeStatus::NoReachableFrontier) << r.failure;
      for (std::size_t i = 1; i < r.trajectory.size(); ++i) {
        ASSERT_EQ(truth(r.trajectory[i]), CellState::Free);
      }
      FrontierClusterSearch search;
      std::vector<FrontierCluster> left;
      search.run(end.belief.map(), end.agent, left);
      EXPECT_TRUE(left.empty());
      const CoverageTarget target = coverageTarget(truth, start, conn);
      for (int y = 0; y < truth.height(); ++y) {
        for (int x = 0; x < truth.width(); ++x) {
          const Cell c{x, y};
          if (!target.coverable(c) || end.belief.explored(c)) continue;
          for (const Cell d : kCardinalOffsets) {
            const Cell n = c + d;
            ASSERT_FALSE(truth.contains(n) && end.belief.map()(n) == CellState::Free) << c;
          }
        }
      }
    }
  }
  EXPECT_GE(complete, episodes / 2);
}

}  // namespace
}  // namespace scout

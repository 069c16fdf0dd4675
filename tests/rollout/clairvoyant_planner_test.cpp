#include "scout/rollout/clairvoyant_planner.hpp"

#include <gtest/gtest.h>

#include "scout/core/error.hpp"
#include "scout/episode/episode.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/rollout/planner_factory.hpp"

namespace scout {
namespace {

struct Map {
  OccupancyGrid truth;
  Cell start;
};

Map randomMap(int side, std::uint64_t seed) {
  RandomRectanglesParams g;
  g.width = g.height = side;
  Map m{generateRandomRectangles(g, seed), {}};
  m.start = *drawStartCell(m.truth, startCellSeed(seed));
  return m;
}

EpisodeRecord runBound(const Map& m, int threads, std::uint64_t seed) {
  PlannerConfig config = defaultPlannerConfig("bound");
  config.lookahead.threads = threads;
  auto planner = makePlanner(config, SensorModel{}, PlannerResources{nullptr, &m.truth});
  EpisodeParams ep;
  ep.seed = seed;
  return runEpisode(m.truth, m.start, *planner, ep);
}

TEST(ClairvoyantPlanner, ChoicesDoNotDependOnTheThreadCount) {
  const Map m = randomMap(24, 4);
  const EpisodeRecord one = runBound(m, 1, 11);
  const EpisodeRecord three = runBound(m, 3, 11);
  ASSERT_TRUE(one.success());
  EXPECT_EQ(one.trajectory, three.trajectory);
}

TEST(ClairvoyantPlanner, PicksTheCheapestRolloutOfTheBaseDecision) {
  // Replays the bound's first decision by hand: the base decision with the same
  // RNG stream, then every candidate's rollout cost on the truth.
  const Map m = randomMap(20, 9);
  PlannerConfig config = defaultPlannerConfig("bound");
  ClairvoyantPlanner bound(config, SensorModel{}, m.truth);
  Belief belief(20, 20);
  belief.scan(m.truth, m.start, Footprint(SensorModel{}));
  Rng rng_a(5);
  const Decision chosen = bound.decide(PlanningContext{belief, m.start, rng_a});

  Rng rng_b(5);
  auto base = makePlanner(defaultPlannerConfig("cost-utility"), SensorModel{});
  const Decision d = base->decide(PlanningContext{belief, m.start, rng_b});
  ASSERT_EQ(d.candidates.size(), chosen.candidates.size());
  const std::uint64_t seed = rng_b.bits();
  const CoverageTarget target = coverageTarget(m.truth, m.start, Connectivity::Four);
  RolloutEvaluator rollouts(defaultPlannerConfig("cost-utility"), SensorModel{}, 0, 1, 1);
  std::vector<RolloutCost> costs(d.candidates.size());
  rollouts.evaluate(RolloutMap{m.truth, target}, belief, m.start, d.candidates, seed, costs);
  EXPECT_EQ(chosen.chosen, cheapestCandidate(d.candidates, costs, d.chosen));
  for (std::size_t i = 0; i < costs.size(); ++i) {
    if (d.candidates[i].reachable) {
      EXPECT_LE(costs[static_cast<std::size_t>(chosen.chosen)].cost, costs[i].cost);
    }
  }
}

// Bertsekas' cost improvement: with a deterministic base among the candidates
// (its own choice, its own path) and full-length rollouts on the truth, the
// look-ahead never takes more steps than its base. Tiny maps of both
// families, the square sensor and a short laser, 4- and 8-connected.
TEST(ClairvoyantPlanner, NeverWorseThanADeterministicBaseOnEveryTinyMap) {
  struct Setting {
    std::string base;
    SensorModel sensor;
    Connectivity connectivity;
  };
  SensorModel laser(SensorShape::Laser, 1);
  laser.laser.range = 4;
  laser.laser.beams = 64;
  const std::vector<Setting> settings = {
      {"nearest", SensorModel(SensorShape::Square, 1), Connectivity::Four},
      {"nearest", laser, Connectivity::Four},
      {"nearest", SensorModel(SensorShape::Square, 1), Connectivity::Eight},
      {"explore-lite", SensorModel(SensorShape::Square, 1), Connectivity::Four},
  };
  int maps = 0;
  int better = 0;
  for (const Setting& s : settings) {
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      RandomRectanglesParams g;
      g.width = g.height = 10;
      const OccupancyGrid truth = generateRandomRectangles(g, seed);
      const Cell start = *drawStartCell(truth, startCellSeed(seed));
      PlannerConfig base = defaultPlannerConfig(s.base);
      base.frontier.evaluator.connectivity = s.connectivity;
      base.explore_lite.min_frontier_size = 0;  // every cluster: it then covers C
      PlannerConfig bound = defaultPlannerConfig("bound");
      bound.lookahead.base = s.base;
      bound.frontier.evaluator.connectivity = s.connectivity;
      bound.explore_lite = base.explore_lite;
      EpisodeParams ep;
      ep.sensor = s.sensor;
      ep.connectivity = s.connectivity;
      ep.seed = seed;
      const PlannerResources resources{nullptr, &truth};
      const auto base_planner = makePlanner(base, s.sensor, resources);
      const auto bound_planner = makePlanner(bound, s.sensor, resources);
      const EpisodeRecord b = runEpisode(truth, start, *base_planner, ep);
      const EpisodeRecord r = runEpisode(truth, start, *bound_planner, ep);
      if (!b.success()) continue;  // nothing to improve on
      ASSERT_TRUE(r.success()) << s.base << " seed " << seed;
      EXPECT_LE(r.steps, b.steps) << s.base << " seed " << seed;
      ++maps;
      better += r.steps < b.steps;
    }
  }
  EXPECT_GE(maps, 120);
  EXPECT_GT(better, 0) << "the look-ahead should find shorter walks on some maps";
}

TEST(ClairvoyantPlanner, NeedsTheTrueMap) {
  EXPECT_THROW(makePlanner(defaultPlannerConfig("bound"), SensorModel{}), ParameterError);
}

}  // namespace
}  // namespace scout

// The rollout evaluator against a brute-force simulation written out here
// (no Exploration, the base policy on its reference evaluation), and its
// independence of the thread count.
#include "scout/rollout/rollout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/grid/motion.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/planner/frontier_planner.hpp"
#include "scout/rollout/planner_factory.hpp"

namespace scout {
namespace {

// The state of a decision partway through a cost-utility episode.
struct DecisionState {
  OccupancyGrid truth;
  CoverageTarget target;
  Belief belief;
  Cell agent;
  Decision decision;
};

DecisionState stateAfter(int side, std::uint64_t seed, int decisions) {
  RandomRectanglesParams g;
  g.width = g.height = side;
  DecisionState s{generateRandomRectangles(g, seed), {}, Belief(side, side), {}, {}};
  s.agent = *drawStartCell(s.truth, startCellSeed(seed));
  s.target = coverageTarget(s.truth, s.agent, Connectivity::Four);
  const SensorModel sensor;
  const Footprint footprint(sensor);
  s.belief.scan(s.truth, s.agent, footprint);
  auto planner = makePlanner(defaultPlannerConfig("cost-utility"), sensor);
  Rng rng(seed);
  for (int q = 0; q <= decisions; ++q) {
    planner->decide(PlanningContext{s.belief, s.agent, rng}, s.decision);
    if (q == decisions || s.decision.best() == nullptr) break;
    for (const Cell next : s.decision.best()->path) {
      if (s.belief.knownOccupied(next)) break;
      s.agent = next;
      s.belief.scan(s.truth, s.agent, footprint);
    }
  }
  return s;
}

// Brute force: step the candidate's path on a belief copy, then the base
// policy (reference evaluation, a fresh planner) until C is covered or the
// horizon: its steps, and the cells of C left unexplored and gained.
struct BruteTrace {
  double steps, unexplored, gained;
  bool done;
};

BruteTrace bruteForceTrace(const DecisionState& s, const std::vector<Cell>& path,
                           std::uint64_t seed, int horizon) {
  const SensorModel sensor;
  const Footprint footprint(sensor);
  Belief belief = s.belief;
  Cell agent = s.agent;
  const auto covered = [&] { return coveredCount(belief.mask(), s.target); };
  const std::size_t at_start = covered();
  const std::int64_t cap = horizon > 0 ? horizon : 20 * s.truth.width() * s.truth.height();
  std::int64_t steps = 0;
  const auto walk = [&](const std::vector<Cell>& cells) {
    for (const Cell next : cells) {
      const auto passable = [&](Cell c) {
        return belief.mask().contains(c) && !belief.knownOccupied(c);
      };
      if (!canStep(passable, agent, next - agent)) return;
      agent = next;
      ++steps;
      belief.scan(s.truth, agent, footprint);
      if (covered() == s.target.coverable_count || steps >= cap) return;
    }
  };
  walk(path);
  PlannerConfig base = defaultPlannerConfig("cost-utility");
  base.frontier.reference = true;
  auto planner = makePlanner(base, sensor);
  Rng rng(seed);
  while (covered() < s.target.coverable_count && steps < cap) {
    const Decision d = planner->decide(PlanningContext{belief, agent, rng});
    if (d.best() == nullptr) break;
    walk(d.best()->path);
  }
  return {static_cast<double>(steps), static_cast<double>(s.target.coverable_count - covered()),
          static_cast<double>(covered() - at_start), covered() == s.target.coverable_count};
}

// A cut rollout extrapolated at its own rate, as rollout.hpp says.
double bruteForceCost(const DecisionState& s, const std::vector<Cell>& path, std::uint64_t seed,
                      int horizon) {
  const BruteTrace t = bruteForceTrace(s, path, seed, horizon);
  if (t.done) return t.steps;
  return t.steps + t.unexplored * std::max(t.steps, 1.0) / std::max(t.gained, 1.0);
}

TEST(RolloutEvaluator, EqualsBruteForceOnTinyMaps) {
  int compared = 0;
  for (const std::uint64_t seed : {3u, 8u, 21u}) {
    for (const int horizon : {0, 25}) {
      const DecisionState s = stateAfter(16, seed, 2);
      ASSERT_GE(s.decision.candidates.size(), 2U);
      RolloutEvaluator rollouts(defaultPlannerConfig("cost-utility"), SensorModel{}, horizon, 2, 1);
      std::vector<RolloutCost> costs(s.decision.candidates.size());
      rollouts.evaluate(RolloutMap{s.truth, s.target}, s.belief, s.agent, s.decision.candidates,
                        seed * 7, costs);
      for (std::size_t i = 0; i < costs.size(); ++i) {
        const Candidate& c = s.decision.candidates[i];
        if (!c.reachable) {
          EXPECT_TRUE(std::isinf(costs[i].cost));
          continue;
        }
        const double expected = (bruteForceCost(s, c.path, deriveSeed(seed * 7, 0), horizon) +
                                 bruteForceCost(s, c.path, deriveSeed(seed * 7, 1), horizon)) /
                                2;
        EXPECT_DOUBLE_EQ(costs[i].cost, expected) << "seed " << seed << " candidate " << i;
        EXPECT_EQ(costs[i].cut, horizon > 0 && costs[i].cost > costs[i].steps);
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 12);
}

// The decision rate: one rate, sum of gains over sum of steps of the stopped
// rollouts of every candidate and seed, extrapolates each stopped rollout.
TEST(RolloutEvaluator, DecisionRateSharesOneRateAcrossCandidates) {
  int cut = 0;
  for (const std::uint64_t seed : {3u, 8u, 21u}) {
    const DecisionState s = stateAfter(24, seed, 2);
    ASSERT_GE(s.decision.candidates.size(), 2U);
    const int horizon = 20;
    RolloutEvaluator rollouts(defaultPlannerConfig("cost-utility"), SensorModel{}, horizon, 2, 2);
    rollouts.setTerminal(RolloutTerminal::DecisionRate);
    std::vector<RolloutCost> costs(s.decision.candidates.size());
    rollouts.evaluate(RolloutMap{s.truth, s.target}, s.belief, s.agent, s.decision.candidates,
                      seed * 7, costs);
    std::vector<BruteTrace> traces;
    double gained = 0, steps = 0;
    for (const Candidate& c : s.decision.candidates) {
      for (const std::uint64_t m : {0u, 1u}) {
        if (!c.reachable) continue;
        traces.push_back(bruteForceTrace(s, c.path, deriveSeed(seed * 7, m), horizon));
        if (!traces.back().done) gained += traces.back().gained, steps += traces.back().steps;
      }
    }
    const double rate = std::max(gained, 1.0) / std::max(steps, 1.0);
    std::size_t t = 0;
    for (std::size_t i = 0; i < costs.size(); ++i) {
      if (!s.decision.candidates[i].reachable) {
        EXPECT_TRUE(std::isinf(costs[i].cost));
        continue;
      }
      double expected = 0;
      for (int m = 0; m < 2; ++m, ++t) {
        const BruteTrace& b = traces[t];
        expected += b.done ? b.steps : b.steps + b.unexplored / rate;
        cut += b.done ? 0 : 1;
      }
      EXPECT_NEAR(costs[i].cost, expected / 2, 1e-9 * expected) << "seed " << seed << " " << i;
    }
  }
  EXPECT_GE(cut, 6);  // the horizon stops most of them
}

TEST(RolloutEvaluator, TerminalNamesRoundTrip) {
  for (const RolloutTerminal t : {RolloutTerminal::OwnRate, RolloutTerminal::DecisionRate}) {
    EXPECT_EQ(parseRolloutTerminal(rolloutTerminalName(t), "terminal"), t);
  }
  EXPECT_THROW(parseRolloutTerminal("own", "terminal"), ParameterError);
}

TEST(RolloutEvaluator, CostsDoNotDependOnThreads) {
  const DecisionState s = stateAfter(30, 5, 3);
  std::vector<std::vector<RolloutCost>> runs;
  for (const int threads : {1, 2, 5}) {
    RolloutEvaluator rollouts(defaultPlannerConfig("cost-utility"), SensorModel{}, 0, 3, threads);
    auto& costs = runs.emplace_back(s.decision.candidates.size());
    rollouts.evaluate(RolloutMap{s.truth, s.target}, s.belief, s.agent, s.decision.candidates, 99,
                      costs);
  }
  for (std::size_t i = 0; i < runs[0].size(); ++i) {
    EXPECT_EQ(runs[0][i].cost, runs[1][i].cost);
    EXPECT_EQ(runs[0][i].cost, runs[2][i].cost);
  }
}

// The default rollouts ask the base policy for its choice only
// (PlanningContext::best_only); the plain ones evaluate every candidate. Both
// must give the same costs and simulated steps, for base policies the bound
// prunes (cost-utility, 4- and 8-connected), one it cannot prune (max-gain)
// and one it leaves to the full evaluation (paper, H4).
TEST(RolloutEvaluator, BestOnlyRolloutsEqualPlainOnes) {
  struct Case {
    const char* planner;
    Connectivity connectivity;
  };
  for (const Case& k :
       {Case{"cost-utility", Connectivity::Four}, Case{"cost-utility", Connectivity::Eight},
        Case{"max-gain", Connectivity::Four}, Case{"paper", Connectivity::Four}}) {
    PlannerConfig base = defaultPlannerConfig(k.planner);
    base.frontier.evaluator.connectivity = k.connectivity;
    for (const auto& [seed, decisions] : {std::pair{1, 2}, std::pair{2, 8}, std::pair{3, 20}}) {
      SCOPED_TRACE(std::string(k.planner) + " connectivity " +
                   std::to_string(static_cast<int>(k.connectivity)) + " seed " +
                   std::to_string(seed) + " after " + std::to_string(decisions));
      const DecisionState s = stateAfter(50, static_cast<std::uint64_t>(seed), decisions);
      ASSERT_GE(s.decision.candidates.size(), 2u);
      const CoverageTarget target = coverageTarget(s.truth, s.agent, k.connectivity);
      std::vector<std::vector<RolloutCost>> runs;
      std::vector<std::uint64_t> simulated;
      for (const bool plain : {true, false}) {
        RolloutEvaluator rollouts(base, SensorModel{}, 0, 2, 1);
        rollouts.setPlain(plain);
        EXPECT_EQ(rollouts.plain(), plain);
        auto& costs = runs.emplace_back(s.decision.candidates.size());
        rollouts.evaluate(RolloutMap{s.truth, target}, s.belief, s.agent, s.decision.candidates,
                          static_cast<std::uint64_t>(seed) * 7, costs);
        simulated.push_back(rollouts.simulatedDecisions());
      }
      EXPECT_EQ(simulated[0], simulated[1]);
      for (std::size_t i = 0; i < runs[0].size(); ++i) {
        EXPECT_EQ(runs[0][i].cost, runs[1][i].cost) << "candidate " << i;
        EXPECT_EQ(runs[0][i].steps, runs[1][i].steps) << "candidate " << i;
        EXPECT_EQ(runs[0][i].cut, runs[1][i].cut) << "candidate " << i;
      }
    }
  }
}

TEST(RolloutEvaluator, RefusesBadParameters) {
  EXPECT_THROW(RolloutEvaluator(defaultPlannerConfig("cost-utility"), SensorModel{}, -1, 1, 1),
               ParameterError);
  EXPECT_THROW(RolloutEvaluator(defaultPlannerConfig("cost-utility"), SensorModel{}, 0, 0, 1),
               ParameterError);
  EXPECT_THROW(RolloutEvaluator(defaultPlannerConfig("bound"), SensorModel{}, 0, 1, 1),
               ParameterError);
}

TEST(CheapestCandidate, TiesGoToThePreferredThenTheLowerIndex) {
  std::vector<Candidate> c(4);
  for (Candidate& x : c) x.reachable = true;
  c[0].reachable = false;
  std::vector<RolloutCost> costs{{1, 1, false}, {5, 5, false}, {3, 3, false}, {3, 3, false}};
  EXPECT_EQ(cheapestCandidate(c, costs, -1), 2);  // 0 is unreachable
  EXPECT_EQ(cheapestCandidate(c, costs, 3), 3);   // a tie keeps the preferred one
  EXPECT_EQ(cheapestCandidate(c, costs, 1), 2);
}

}  // namespace
}  // namespace scout

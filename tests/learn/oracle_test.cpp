#include "scout/learn/oracle.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scout/core/error.hpp"
#include "scout/episode/episode.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "support/ascii_grid.hpp"

namespace scout::learn {
namespace {

// A corridor: with r = 1 every step to the right explores the next column of
// three cells, so V_T and the Full objective are known by hand.
const std::initializer_list<std::string> kCorridor{
    "##########",
    "#S.......#",
    "##########",
};

OracleParams corridorParams(int horizon) {
  OracleParams p;
  p.horizon = horizon;
  p.sensor.radius = 1;
  return p;
}

Mask scanned(const OccupancyGrid& truth, Cell at, const SensorModel& sensor) {
  Belief b(truth.width(), truth.height());
  b.scan(truth, at, Footprint(sensor));
  return b.mask();
}

TEST(Oracle, CorridorValuesByHand) {
  const OccupancyGrid truth = testing::asciiGrid(kCorridor);
  const Cell start = testing::findMark(kCorridor, 'S');
  for (int t = 1; t <= 3; ++t) {
    OracleParams p = corridorParams(t);
    Oracle oracle(truth, start, p);
    const Mask mask = scanned(truth, start, p.sensor);
    // Travelling to (2, 1) explores column 3; each later step one more column.
    EXPECT_EQ(oracle.label(mask, start, {2, 1}, 7), 3.0 * t) << "T = " << t;
    EXPECT_EQ(referenceLabel(truth, start, p, mask, start, {2, 1}, 7), 3.0 * t);
    p.objective = OracleObjective::Full;
    Oracle full(truth, start, p);
    EXPECT_EQ(full.label(mask, start, {2, 1}, 7), (3.0 - 12.0) * t);
  }
}

TEST(Oracle, CoverageCompleteIsTerminal) {
  const OccupancyGrid truth = testing::asciiGrid(kCorridor);
  const Cell start = testing::findMark(kCorridor, 'S');
  Oracle oracle(truth, start, corridorParams(3));
  // From (6, 1), reaching (7, 1) explores column 8; one more step to (8, 1)
  // explores the wall column 9 and completes C, after which nothing counts.
  Mask mask = scanned(truth, start, corridorParams(1).sensor);
  for (int x = 0; x <= 7; ++x)
    for (int y = 0; y < 3; ++y) mask(Cell{x, y}) = 1;
  EXPECT_EQ(oracle.label(mask, {6, 1}, {7, 1}, 1), 3.0);
  EXPECT_EQ(oracle.value(mask, {6, 1}, 0, 1), 0.0);
}

TEST(Oracle, UnreachablePointIsNaN) {
  const std::initializer_list<std::string> rows{
      "#######",
      "#S.#..#",
      "#######",
  };
  const OccupancyGrid truth = testing::asciiGrid(rows);
  const Cell start = testing::findMark(rows, 'S');
  Oracle oracle(truth, start, corridorParams(1));
  Mask mask(truth.width(), truth.height(), 1);
  EXPECT_TRUE(std::isnan(oracle.label(mask, start, {4, 1}, 1)));
}

TEST(Oracle, RejectsBadParameters) {
  const OccupancyGrid truth = testing::asciiGrid(kCorridor);
  OracleParams p;
  p.horizon = 0;
  EXPECT_THROW(Oracle(truth, {1, 1}, p), ParameterError);
  p.horizon = 1;
  EXPECT_THROW(Oracle(truth, {0, 0}, p), ParameterError);
  Oracle oracle(truth, {1, 1}, p);
  EXPECT_THROW((void)oracle.label(Mask(3, 3, 0), {1, 1}, {2, 1}, 1), ParameterError);
}

// Records (mask, agent, candidate points) at the decisions of an episode.
struct Snapshot {
  Mask mask;
  Cell agent;
  std::vector<Cell> points;
};
class Recorder final : public EpisodeObserver {
 public:
  void onDecision(const Decision& decision, const Belief& belief, Cell agent,
                  std::int64_t) override {
    Snapshot& s = snapshots.emplace_back();
    s.mask = belief.mask();
    s.agent = agent;
    for (const Candidate& c : decision.candidates) s.points.push_back(c.point);
  }
  std::vector<Snapshot> snapshots;
};

struct Case {
  int horizon;
  int samples;
  OracleObjective objective;
  int n;
  int k;
  bool occlusion;
  Connectivity connectivity;
};

// The fast oracle equals the plain tree search exactly, on the states a real
// planner visits on small random maps, for every look-ahead and variant.
TEST(Oracle, MatchesBruteForceTreeSearch) {
  const std::vector<Case> cases{
      {1, 1, OracleObjective::Gain, 15, 12, false, Connectivity::Four},
      {2, 1, OracleObjective::Gain, 5, 3, false, Connectivity::Four},
      {3, 1, OracleObjective::Gain, 3, 2, false, Connectivity::Four},
      {2, 1, OracleObjective::Full, 5, 3, false, Connectivity::Four},
      {3, 1, OracleObjective::Full, 3, 1, false, Connectivity::Four},
      {2, 1, OracleObjective::Gain, 4, 2, true, Connectivity::Four},
      {2, 1, OracleObjective::Full, 4, 2, false, Connectivity::Eight},
      {1, 4, OracleObjective::Gain, 6, 3, false, Connectivity::Four},
  };
  int compared = 0;
  for (const Case& c : cases) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      RandomRectanglesParams map;
      map.width = 12 + static_cast<int>(seed);
      map.height = 11;
      map.max_obstacle_size = 3;
      const OccupancyGrid truth = generateRandomRectangles(map, seed);
      const Cell start = *drawStartCell(truth, seed);
      OracleParams p;
      p.horizon = c.horizon;
      p.samples = c.samples;
      p.objective = c.objective;
      p.sampling = {c.n, c.k};
      p.sensor.radius = 1;
      p.sensor.occlusion = c.occlusion;
      p.connectivity = c.connectivity;
      PlannerConfig config = defaultPlannerConfig("cost-utility");
      config.frontier.evaluator.connectivity = c.connectivity;
      auto planner = makePlanner(config, p.sensor);
      EpisodeParams ep;
      ep.sensor = p.sensor;
      ep.connectivity = c.connectivity;
      ep.seed = seed;
      Recorder recorder;
      runEpisode(truth, start, *planner, ep, &recorder);
      Oracle oracle(truth, start, p);
      for (std::size_t q = 0; q < recorder.snapshots.size(); q += 3) {
        const Snapshot& s = recorder.snapshots[q];
        std::vector<double> fast(s.points.size());
        oracle.labelAll(s.mask, s.agent, s.points, q, fast);
        for (std::size_t i = 0; i < s.points.size(); ++i) {
          const double ref =
              referenceLabel(truth, start, p, s.mask, s.agent, s.points[i], deriveSeed(q, i));
          if (std::isnan(ref)) {
            EXPECT_TRUE(std::isnan(fast[i]));
          } else {
            ASSERT_EQ(fast[i], ref) << "T " << c.horizon << " map " << seed << " decision " << q
                                    << " point " << s.points[i];
          }
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 300);
}

TEST(Oracle, LabelsDoNotDependOnThreads) {
  RandomRectanglesParams map;
  map.width = map.height = 30;
  const OccupancyGrid truth = generateRandomRectangles(map, 5);
  const Cell start = *drawStartCell(truth, 5);
  OracleParams p;
  p.horizon = 2;
  p.sampling = {6, 4};
  Belief belief(truth.width(), truth.height());
  belief.scan(truth, start, Footprint(p.sensor));
  PlannerConfig config = defaultPlannerConfig("cost-utility");
  auto planner = makePlanner(config, p.sensor);
  Rng rng(1);
  const Decision d = planner->decide(PlanningContext{belief, start, rng});
  std::vector<Cell> points;
  for (const Candidate& c : d.candidates) points.push_back(c.point);
  ASSERT_GE(points.size(), 3U);
  std::vector<double> one(points.size()), four(points.size());
  Oracle serial(truth, start, p);
  serial.labelAll(belief.mask(), start, points, 99, one);
  p.threads = 4;
  Oracle parallel(truth, start, p);
  parallel.labelAll(belief.mask(), start, points, 99, four);
  EXPECT_EQ(one, four);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(serial.label(belief.mask(), start, points[i], deriveSeed(99, i)), one[i]);
  }
}

}  // namespace
}  // namespace scout::learn

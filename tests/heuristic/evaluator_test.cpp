#include "scout/heuristic/evaluator.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scout/core/error.hpp"
#include "scout/episode/episode.hpp"
#include "scout/episode/exploration.hpp"
#include "scout/frontier/frontier.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/rooms_generator.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/io/map_file.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "scout/search/astar.hpp"
#include "scout/search/passability.hpp"
#include "support/ascii_grid.hpp"
#include "support/window_model.hpp"

namespace scout {
namespace {

TEST(Evaluator, HandComputedTermsOnAnEmptyMap) {
  // 9 x 1 corridor, agent at x = 0 with r = 1: explored x = 0..1.
  const OccupancyGrid truth(9, 1, CellState::Free);
  Belief belief(9, 1);
  const SensorModel sensor{SensorShape::Square, 1, false};
  const Footprint fp(sensor);
  belief.scan(truth, Cell{0, 0}, fp);
  EvaluatorParams params;
  params.weights = {1, 2, 0, 0};
  CandidateEvaluator fast(params, fp);
  std::vector<Candidate> out;
  const std::vector<Cell> points{{1, 0}, {4, 0}};
  const int best = fast.evaluate(belief, Cell{0, 0}, points, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].h2, 1);
  EXPECT_EQ(out[0].h1, 1);  // from x = 1 the scan reaches x = 2
  EXPECT_EQ(out[1].h2, 4);
  EXPECT_EQ(out[1].h1, 4);  // x = 2..5
  EXPECT_EQ(out[0].score, 1 - 2);
  EXPECT_EQ(out[1].score, 4 - 8);
  EXPECT_EQ(best, 0);
  EXPECT_EQ(out[1].newly_explored, (std::vector<std::uint32_t>{2, 3, 4, 5}));
}

TEST(Evaluator, UnreachablePointsAreDropped) {
  const auto truth = testing::asciiGrid({
      "...#.",
      "...#.",
      "...#.",
  });
  Belief belief(truth.width(), truth.height());
  const Footprint fp(SensorModel{SensorShape::Square, 3, false});
  belief.scan(truth, Cell{0, 1}, fp);  // sees the whole wall
  CandidateEvaluator fast(EvaluatorParams{}, fp);
  std::vector<Candidate> out;
  const std::vector<Cell> points{{4, 1}, {2, 1}};
  EXPECT_EQ(fast.evaluate(belief, Cell{0, 1}, points, out), 0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].point, (Cell{2, 1}));
}

TEST(Evaluator, PocketFilterFiresOnlyNearAPocket) {
  Mask mask(11, 11, 1);
  mask(Cell{5, 5}) = 0;  // a single unexplored cell
  const PocketFilterParams filters;
  const auto explored = [&mask](Cell c) { return mask(c) != 0; };
  // At (6, 5) the 5 x 5 window holds the pocket: 23 of 24 -> F1 quiet; the
  // 7 x 7 window: 47 of 48 -> F2 fires.
  EXPECT_EQ(pocketFilter(filters, 11, 11, Cell{6, 5}, explored), 1);
  Mask open(11, 11, 0);
  EXPECT_EQ(pocketFilter(filters, 11, 11, Cell{5, 5}, [&open](Cell c) { return open(c) != 0; }), 0);
  // Out-of-grid counts as explored: a corner cell of a fully explored map fires.
  EXPECT_EQ(pocketFilter(filters, 11, 11, Cell{0, 0}, explored), 1);
}

// The filter stops counting early; this checks it against the plain sums.
TEST(Evaluator, PocketFilterEqualsPlainWindowSums) {
  const PocketFilterParams filters;
  Rng rng(4);
  for (int trial = 0; trial < 300; ++trial) {
    Mask mask(12, 10, 1);
    const auto holes = rng.uniformInt(0, 6);
    for (int h = 0; h < holes; ++h) {
      mask(Cell{static_cast<int>(rng.uniformInt(0, 11)), static_cast<int>(rng.uniformInt(0, 9))}) =
          0;
    }
    const Cell p{static_cast<int>(rng.uniformInt(0, 11)), static_cast<int>(rng.uniformInt(0, 9))};
    int expected = 0;
    for (std::size_t f = 0; f < 3; ++f) {
      const int half = filters.sizes[f] / 2;
      int sum = 0;
      for (int dy = -half; dy <= half; ++dy)
        for (int dx = -half; dx <= half; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const Cell c{p.x + dx, p.y + dy};
          sum += !mask.contains(c) || mask(c) != 0;
        }
      expected |= sum >= filters.thresholds[f];
    }
    ASSERT_EQ(pocketFilter(filters, 12, 10, p, [&mask](Cell c) { return mask(c) != 0; }), expected)
        << "trial " << trial;
  }
}

TEST(Evaluator, RejectsNegativeWeightsAndGammaWithoutModel) {
  EvaluatorParams params;
  params.weights.beta = -1;
  EXPECT_THROW(params.validate(), ParameterError);
  params.weights = {1, 1, 1, 0};
  const Footprint fp(SensorModel{});
  EXPECT_THROW(CandidateEvaluator(params, fp, nullptr), ParameterError);
}

// Runs episodes with the fast planner and, at every decision, evaluates the
// same sampled points with the reference: same candidates, terms and choice.
class CompareWithReference final : public EpisodeObserver {
 public:
  CompareWithReference(const EvaluatorParams& params, const SensorModel& sensor,
                       FutureReturnModel* h3)
      : params_(params), footprint_(sensor), h3_(h3) {}
  void onDecision(const Decision& decision, const Belief& belief, Cell agent,
                  std::int64_t) override {
    if (decision.exhaustive) return;  // compared by the whole-episode test
    if (seen_++ % every != 0) return;
    std::vector<Candidate> ref;
    const int chosen =
        evaluateReference(params_, footprint_, h3_, belief, agent, decision.sampled, ref);
    ++decisions;
    ASSERT_EQ(chosen, decision.chosen);
    ASSERT_EQ(ref.size(), decision.candidates.size());
    for (std::size_t i = 0; i < ref.size(); ++i) {
      const Candidate& a = decision.candidates[i];
      const Candidate& b = ref[i];
      ASSERT_EQ(a.point, b.point);
      ASSERT_EQ(a.path, b.path) << "candidate " << i;
      ASSERT_DOUBLE_EQ(a.h2, b.h2);
      ASSERT_EQ(a.h1, b.h1);
      ASSERT_EQ(a.h3, b.h3);
      ASSERT_EQ(a.h4, b.h4);
      ASSERT_EQ(a.newly_explored, b.newly_explored);
      ASSERT_DOUBLE_EQ(a.score, b.score);
    }
  }
  int decisions = 0;
  int every = 1;  ///< compares every this many decisions (the reference can be slow)

 private:
  int seen_ = 0;
  EvaluatorParams params_;
  Footprint footprint_;
  FutureReturnModel* h3_;
};

struct Variant {
  const char* label;
  Connectivity connectivity;
  SensorModel sensor;
  PocketFilterMask filter_mask;
  bool structured;
  PocketFilterReading reading{};  ///< only its filter options are used (the mask is above)
  int size = 0;                   ///< map side [cells]; 0: 32 for rooms, 30 for rectangles
  std::uint64_t seeds = 6;
};

class FastEqualsReference : public ::testing::TestWithParam<Variant> {};

TEST_P(FastEqualsReference, OnSeededEpisodes) {
  const Variant v = GetParam();
  testing::WindowModel model;
  for (std::uint64_t seed = 0; seed < v.seeds; ++seed) {
    OccupancyGrid truth;
    if (v.structured) {
      RoomsParams rooms;
      rooms.width = rooms.height = v.size > 0 ? v.size : 32;
      truth = generateRooms(rooms, seed);
    } else {
      RandomRectanglesParams p;
      p.width = p.height = v.size > 0 ? v.size : 30;
      truth = generateRandomRectangles(p, seed);
    }
    const Cell start = *drawStartCell(truth, seed);
    PlannerConfig config = defaultPlannerConfig("paper");
    config.frontier.evaluator.connectivity = v.connectivity;
    config.frontier.evaluator.filter_mask = v.filter_mask;
    config.frontier.evaluator.filters.combine = v.reading.combine;
    config.frontier.evaluator.filters.set = v.reading.set;
    config.frontier.evaluator.filters.counts = v.reading.counts;
    config.frontier.evaluator.filters.compare = v.reading.compare;
    config.frontier.evaluator.weights = {1, 12, 0.5, 20};
    auto planner = makePlanner(config, v.sensor, {.h3 = &model});
    EpisodeParams ep;
    ep.sensor = v.sensor;
    ep.connectivity = v.connectivity;
    ep.seed = seed;
    CompareWithReference compare(config.frontier.evaluator, v.sensor, &model);
    const EpisodeRecord fast = runEpisode(truth, start, *planner, ep, &compare);
    if (::testing::Test::HasFatalFailure()) return;
    EXPECT_TRUE(fast.success()) << fast.failure;
    EXPECT_GT(compare.decisions, 0);
    // The whole episode with the reference planner takes the same steps.
    config.frontier.reference = true;
    auto reference = makePlanner(config, v.sensor, {.h3 = &model});
    const EpisodeRecord slow = runEpisode(truth, start, *reference, ep);
    EXPECT_EQ(fast.trajectory, slow.trajectory) << v.label << " seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Variants, FastEqualsReference,
    ::testing::Values(Variant{"paper",
                              Connectivity::Four,
                              {SensorShape::Square, 3, false},
                              PocketFilterMask::Current,
                              false},
                      Variant{"rooms",
                              Connectivity::Four,
                              {SensorShape::Square, 3, false},
                              PocketFilterMask::Current,
                              true},
                      Variant{"eight",
                              Connectivity::Eight,
                              {SensorShape::Square, 2, false},
                              PocketFilterMask::Temp,
                              false},
                      Variant{"circle-occluded",
                              Connectivity::Four,
                              {SensorShape::Circle, 3, true},
                              PocketFilterMask::Temp,
                              true},
                      // The laser (issue 13): headings along the paths.
                      Variant{"laser",
                              Connectivity::Four,
                              {SensorShape::Laser, 3, false, {6, 120, 40, 0, 0}},
                              PocketFilterMask::Temp,
                              true},
                      Variant{"laser_noisy_eight",
                              Connectivity::Eight,
                              {SensorShape::Laser, 3, false, {5, 360, 90, 1, 3}},
                              PocketFilterMask::TempWithoutPoint,
                              false},
                      Variant{"r1",
                              Connectivity::Four,
                              {SensorShape::Square, 1, false},
                              PocketFilterMask::Temp,
                              false},
                      // The other readings of H4 (issue 10).
                      Variant{"without_point_all",
                              Connectivity::Four,
                              {SensorShape::Square, 3, false},
                              PocketFilterMask::TempWithoutPoint,
                              false,
                              {PocketFilterMask::TempWithoutPoint, PocketFilterCombine::All}},
                      Variant{"free_gt_count",
                              Connectivity::Four,
                              {SensorShape::Square, 3, false},
                              PocketFilterMask::Current,
                              true,
                              {PocketFilterMask::Current, PocketFilterCombine::Count,
                               PocketFilterSet::All, PocketFilterCounts::ExploredFree,
                               PocketFilterCompare::Above}},
                      Variant{"temp_free_fraction",
                              Connectivity::Four,
                              {SensorShape::Square, 3, false},
                              PocketFilterMask::Temp,
                              false,
                              {PocketFilterMask::Temp, PocketFilterCombine::Fraction,
                               PocketFilterSet::All, PocketFilterCounts::ExploredFree}},
                      Variant{"temp_larger",
                              Connectivity::Four,
                              {SensorShape::Square, 3, false},
                              PocketFilterMask::Temp,
                              true,
                              {PocketFilterMask::Temp, PocketFilterCombine::Any,
                               PocketFilterSet::LargerThanFootprint}},
                      Variant{"without_point_eight_r2",
                              Connectivity::Eight,
                              {SensorShape::Square, 2, false},
                              PocketFilterMask::TempWithoutPoint,
                              false,
                              {PocketFilterMask::TempWithoutPoint, PocketFilterCombine::Count,
                               PocketFilterSet::LargerThanFootprint, PocketFilterCounts::Explored,
                               PocketFilterCompare::Above}},
                      // Large occluded footprints (issue 13): the per-decision
                      // visibility cache against the reference's full scans.
                      Variant{"occluded_r10",
                              Connectivity::Four,
                              {SensorShape::Circle, 10, true},
                              PocketFilterMask::Temp,
                              true,
                              {},
                              64,
                              3},
                      Variant{"occluded_r25",
                              Connectivity::Four,
                              {SensorShape::Circle, 25, true},
                              PocketFilterMask::TempWithoutPoint,
                              true,
                              {PocketFilterMask::TempWithoutPoint},
                              56,
                              1},
                      Variant{"occluded_square_r10_eight",
                              Connectivity::Eight,
                              {SensorShape::Square, 10, true},
                              PocketFilterMask::Current,
                              false,
                              {},
                              60,
                              2},
                      // The laser's per-heading cache (issue 13), range 20 at
                      // 360 degrees, and a noisy narrow one with 8-connected motion.
                      Variant{"laser_r20",
                              Connectivity::Four,
                              {SensorShape::Laser, 3, false, {20, 360, 360, 0, 0}},
                              PocketFilterMask::TempWithoutPoint,
                              true,
                              {PocketFilterMask::TempWithoutPoint},
                              56,
                              1},
                      Variant{"laser_r12_noisy_eight",
                              Connectivity::Eight,
                              {SensorShape::Laser, 3, false, {12, 180, 120, 2, 5}},
                              PocketFilterMask::Temp,
                              true,
                              {},
                              48,
                              2},
                      Variant{"without_point_occluded",
                              Connectivity::Four,
                              {SensorShape::Circle, 3, true},
                              PocketFilterMask::TempWithoutPoint,
                              true,
                              {PocketFilterMask::TempWithoutPoint, PocketFilterCombine::Fraction,
                               PocketFilterSet::All, PocketFilterCounts::ExploredFree}}),
    [](const ::testing::TestParamInfo<Variant>& param_info) {
      std::string s = param_info.param.label;
      for (char& c : s)
        if (c == '-') c = '_';
      return s;
    });

// The literature's setting (issue 25): a published 640 x 480 DungeonMap, a
// 360-degree laser of range 80 with 720 beams, cost-utility's weights. Casts
// there skip the beam tree's blocked and fully explored subtrees, which small
// maps rarely exercise; every other decision of a whole episode is checked
// against the reference's scans one by one.
TEST(Evaluator, LaserRange80OnADungeonMapEqualsTheReference) {
  const io::MapFile file =
      io::readMap(std::filesystem::path(SCOUT_DATA_DIR) / "dungeon/train/103.png");
  ASSERT_TRUE(file.start.has_value());
  const OccupancyGrid truth = io::toTruth(file.cells);
  SensorModel sensor(SensorShape::Laser, 1);
  sensor.laser.range = 80;
  sensor.laser.beams = 720;
  PlannerConfig config = defaultPlannerConfig("cost-utility");
  auto planner = makePlanner(config, sensor);
  EpisodeParams ep;
  ep.sensor = sensor;
  ep.done_unexplored = 250;
  CompareWithReference compare(config.frontier.evaluator, sensor, nullptr);
  compare.every = 2;
  const EpisodeRecord fast = runEpisode(truth, *file.start, *planner, ep, &compare);
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_TRUE(fast.success()) << fast.failure;
  EXPECT_GE(compare.decisions, 8);
}

// H1 predicts the laser's real scans: on a map with no obstacles (so treating
// unknown as free is the truth), following a candidate's path explores
// exactly the cells the candidate listed, heading along each step.
// The baselines' weights (no H3, no H4: the sweep writes no stamps) with the
// square footprint's word-at-a-time sweep at radii whose segments span one,
// two and three 64-bit words, on maps that are not square and whose rows do
// not start on a word boundary, and with a circle (the cell-by-cell sweep).
TEST(Evaluator, CostUtilityWeightsFastEqualsReference) {
  struct Case {
    SensorModel sensor;
    Connectivity connectivity;
    int width, height;
  };
  const Case cases[] = {
      {{SensorShape::Square, 3, false}, Connectivity::Four, 37, 23},
      {{SensorShape::Square, 3, false}, Connectivity::Eight, 23, 37},
      {{SensorShape::Square, 1, false}, Connectivity::Four, 30, 30},
      {{SensorShape::Square, 40, false}, Connectivity::Four, 101, 67},
      {{SensorShape::Circle, 3, false}, Connectivity::Four, 37, 23},
  };
  for (const Case& k : cases) {
    for (std::uint64_t seed = 0; seed < 3; ++seed) {
      RandomRectanglesParams p;
      p.width = k.width;
      p.height = k.height;
      const OccupancyGrid truth = generateRandomRectangles(p, seed);
      const Cell start = *drawStartCell(truth, seed);
      PlannerConfig config = defaultPlannerConfig("cost-utility");
      config.frontier.evaluator.connectivity = k.connectivity;
      auto planner = makePlanner(config, k.sensor);
      EpisodeParams ep;
      ep.sensor = k.sensor;
      ep.connectivity = k.connectivity;
      ep.seed = seed;
      CompareWithReference compare(config.frontier.evaluator, k.sensor, nullptr);
      const EpisodeRecord fast = runEpisode(truth, start, *planner, ep, &compare);
      if (::testing::Test::HasFatalFailure()) return;
      EXPECT_TRUE(fast.success()) << fast.failure;
      EXPECT_GT(compare.decisions, 0);
      config.frontier.reference = true;
      auto reference = makePlanner(config, k.sensor);
      EXPECT_EQ(fast.trajectory, runEpisode(truth, start, *reference, ep).trajectory)
          << "r " << k.sensor.radius << " seed " << seed;
    }
  }
}

TEST(Evaluator, LaserPredictionEqualsTheRealScansAlongThePath) {
  const OccupancyGrid truth(30, 24, CellState::Free);
  const CoverageTarget target = coverageTarget(truth, Cell{4, 5}, Connectivity::Four);
  for (const LaserParams& laser : {LaserParams{7, 90, 30, 0, 0}, LaserParams{9, 200, 120, 2, 11}}) {
    SensorModel sensor;
    sensor.shape = SensorShape::Laser;
    sensor.laser = laser;
    const Footprint fp(sensor);
    Exploration world(truth, target, fp, Cell{4, 5});
    const std::vector<Cell> steps{{5, 5}, {5, 6}, {6, 6}};  // a heading of its own
    world.follow(steps, 1000);
    std::vector<Cell> frontier;
    sobelFrontier(world.belief().mask(), world.belief().map(), world.agent(), frontier);
    ASSERT_FALSE(frontier.empty());
    CandidateEvaluator fast(EvaluatorParams{}, fp);
    std::vector<Candidate> out;
    fast.evaluate(world.belief(), world.agent(), frontier, out);
    ASSERT_FALSE(out.empty());
    for (const Candidate& c : out) {
      Exploration copy(truth, target, fp, world.belief(), world.agent());
      copy.follow(c.path, 100000);
      std::vector<std::uint32_t> fresh;
      for (std::size_t j = 0; j < truth.size(); ++j) {
        if (copy.belief().mask()[j] && !world.belief().mask()[j]) {
          fresh.push_back(static_cast<std::uint32_t>(j));
        }
      }
      EXPECT_EQ(fresh, c.newly_explored);
    }
  }
}

TEST(Evaluator, PathLengthsEqualPerCandidateAStar) {
  RandomRectanglesParams p;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const OccupancyGrid truth = generateRandomRectangles(p, seed);
    const Cell start = *drawStartCell(truth, seed);
    Belief belief(truth.width(), truth.height());
    const Footprint fp(SensorModel{});
    belief.scan(truth, start, fp);
    std::vector<Cell> frontier;
    sobelFrontier(belief.mask(), belief.map(), start, frontier);
    for (Connectivity conn : {Connectivity::Four, Connectivity::Eight}) {
      EvaluatorParams params;
      params.connectivity = conn;
      CandidateEvaluator fast(params, fp);
      std::vector<Candidate> out;
      fast.evaluate(belief, start, frontier, out);
      search::AStar astar(search::SearchOptions{conn});
      const auto passable = search::makePassability(belief.map());
      for (const Candidate& c : out) {
        const auto r = astar.find(passable, start, c.point);
        ASSERT_TRUE(r.found());
        EXPECT_NEAR(r.length, c.h2, 1e-9);
      }
    }
  }
}

// evaluateBest (for callers that read only the choice) against evaluate() on
// the decisions of whole episodes: the same best point, path and score, with
// no more candidates than evaluate() lists; and some decisions must be pruned,
// or the bound would be untested.
class CompareBestOnly final : public EpisodeObserver {
 public:
  CompareBestOnly(const EvaluatorParams& params, const SensorModel& sensor)
      : footprint_(sensor), best_only_(params, footprint_) {}
  void onDecision(const Decision& d, const Belief& belief, Cell agent, std::int64_t) override {
    const int chosen = best_only_.evaluateBest(belief, agent, d.sampled, out_);
    ++decisions;
    if (d.exhaustive) return;  // evaluated on the whole frontier, not on d.sampled
    const Candidate* best = d.best();
    ASSERT_EQ(chosen < 0, best == nullptr);
    if (best == nullptr) return;
    const Candidate& c = out_[static_cast<std::size_t>(chosen)];
    EXPECT_EQ(c.point, best->point);
    EXPECT_EQ(c.path, best->path);
    EXPECT_EQ(c.score, best->score);
    EXPECT_EQ(c.newly_explored, best->newly_explored);
    EXPECT_LE(out_.size(), d.candidates.size());
    pruned += out_.size() < d.candidates.size();
  }
  int decisions = 0;
  int pruned = 0;

 private:
  Footprint footprint_;
  CandidateEvaluator best_only_;
  std::vector<Candidate> out_;
};

TEST(Evaluator, BestOnlyChoosesAsTheFullEvaluation) {
  struct Case {
    const char* planner;
    SensorModel sensor;
    Connectivity connectivity;
    bool prunes;
  };
  const Case cases[] = {
      {"cost-utility", {SensorShape::Square, 3, false}, Connectivity::Four, true},
      {"cost-utility", {SensorShape::Square, 3, false}, Connectivity::Eight, true},
      {"cost-utility", {SensorShape::Circle, 4, false}, Connectivity::Four, true},
      {"cost-utility", {SensorShape::Square, 3, true}, Connectivity::Four, false},  // rays
      {"max-gain", {SensorShape::Square, 3, false}, Connectivity::Four, false},
      {"paper", {SensorShape::Square, 3, false}, Connectivity::Four, false},  // H4
  };
  for (const Case& k : cases) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(std::string(k.planner) + " seed " + std::to_string(seed));
      const OccupancyGrid truth = generateRandomRectangles(RandomRectanglesParams{}, seed);
      const Cell start = *drawStartCell(truth, seed);
      PlannerConfig config = defaultPlannerConfig(k.planner);
      config.frontier.evaluator.connectivity = k.connectivity;
      auto planner = makePlanner(config, k.sensor);
      EpisodeParams ep;
      ep.sensor = k.sensor;
      ep.connectivity = k.connectivity;
      ep.seed = seed;
      CompareBestOnly compare(config.frontier.evaluator, k.sensor);
      runEpisode(truth, start, *planner, ep, &compare);
      if (::testing::Test::HasFatalFailure()) return;
      EXPECT_GT(compare.decisions, 10);
      if (k.prunes) {
        EXPECT_GT(compare.pruned, compare.decisions / 2);
      } else {
        EXPECT_EQ(compare.pruned, 0);
      }
    }
  }
}
}  // namespace
}  // namespace scout

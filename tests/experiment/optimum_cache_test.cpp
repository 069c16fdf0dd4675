#include "scout/experiment/optimum_cache.hpp"

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <tuple>

#include "experiment_test_support.hpp"
#include "scout/experiment/runner.hpp"

namespace scout::experiment {
namespace {

using testing::TempFolder;
namespace fs = std::filesystem;

// Six 16 x 16 maps, the square r = 2 sensor, the planners given.
std::string configText(const std::string& planners, const std::string& extra_sets = "") {
  return "name = \"opt\"\nepisodes = 2\nstart = \"per-map\"\noptimum = true\n"
         "optimum_time_limit = 60\noptimum_perturbations = 20\n"
         "[world]\nradius = 2\n"
         "[[map_sets]]\nname = \"rect\"\ngenerator = \"rectangles\"\nsize = 16\ncount = 6\n"
         "base_seed = 11\n" +
         extra_sets + planners;
}

const std::string kTwoPlanners =
    "[[planners]]\nname = \"cu\"\nplanner = \"cost-utility\"\n"
    "[[planners]]\nname = \"nearest\"\nplanner = \"nearest\"\n";

RunOptions options(const fs::path& db, int jobs = 2) {
  RunOptions o;
  o.db = db;
  o.jobs = jobs;
  o.progress = ProgressStyle::None;
  return o;
}

using Key = std::pair<std::string, int>;  // map set, map index
std::map<Key, std::pair<std::int64_t, std::int64_t>> optimaOf(const fs::path& db) {
  const ResultStore store(db, ResultStore::Mode::ReadOnly);
  std::map<Key, std::pair<std::int64_t, std::int64_t>> out;
  for (const MapOptimum& m : store.mapOptima(
           nlohmann::json::parse(*store.meta("optimum")).at("params_hash").get<std::string>())) {
    out[{m.map_set, m.map_index}] = {m.optimum.lb, m.optimum.ub};
  }
  return out;
}

TEST(OptimumCacheTest, MapFingerprintIsTheContent) {
  OccupancyGrid a(8, 6, CellState::Free);
  OccupancyGrid b = a;
  EXPECT_EQ(mapFingerprint(a), mapFingerprint(b));
  EXPECT_EQ(mapFingerprint(a).size(), 16u);
  b(Cell{3, 2}) = CellState::Occupied;
  EXPECT_NE(mapFingerprint(a), mapFingerprint(b));
  EXPECT_NE(mapFingerprint(OccupancyGrid(6, 8, CellState::Free)), mapFingerprint(a));
}

TEST(OptimumCacheTest, ParamsFollowTheWorldAndTheSettings) {
  const ExperimentConfig config = parseExperimentConfig(configText(kTwoPlanners), "o.toml", ".");
  const optimum::OptimumParams p = optimumParams(config);
  EXPECT_EQ(p.sensor.radius, 2);
  EXPECT_DOUBLE_EQ(p.upper.time_limit_s, 30);
  EXPECT_DOUBLE_EQ(p.lower.lp_params.time_limit_s, 30);
  EXPECT_EQ(p.upper.perturbations, 20);
  ExperimentConfig other = config;
  other.world.sensor.radius = 3;
  EXPECT_NE(optimumParamsHash(config), optimumParamsHash(other));
  other = config;
  other.world.max_steps = 1000;  // no part of the optimum
  EXPECT_EQ(optimumParamsHash(config), optimumParamsHash(other));
}

TEST(OptimumCacheTest, SecondRunComputesNothing) {
  TempFolder dir;
  const ExperimentConfig config = parseExperimentConfig(configText(kTwoPlanners), "o.toml", ".");
  const RunSummary first = runExperiment(config, options(dir / "r.sqlite"));
  EXPECT_EQ(first.optima_computed, 6u);
  EXPECT_EQ(first.optima_cached, 0u);
  const RunSummary second = runExperiment(config, options(dir / "r.sqlite"));
  EXPECT_EQ(second.optima_computed, 0u);
  EXPECT_EQ(second.optima_cached, 6u);
  EXPECT_EQ(second.ran, 0u);
  // A planner added with --extend plays the same maps: still nothing to compute.
  const ExperimentConfig more = parseExperimentConfig(
      configText(kTwoPlanners + "[[planners]]\nname = \"mg\"\nplanner = \"max-gain\"\n"), "o.toml",
      ".");
  RunOptions extend = options(dir / "r.sqlite");
  extend.extend = true;
  const RunSummary third = runExperiment(more, extend);
  EXPECT_EQ(third.optima_computed, 0u);
  EXPECT_EQ(third.ran, 12u);
  EXPECT_EQ(ResultStore(dir / "r.sqlite", ResultStore::Mode::ReadOnly).optimumCount(), 6u);
}

TEST(OptimumCacheTest, TheSameMapInTwoSetsIsComputedOnce) {
  TempFolder dir;
  const ExperimentConfig config = parseExperimentConfig(
      configText(kTwoPlanners,
                 "[[map_sets]]\nname = \"again\"\ngenerator = \"rectangles\"\n"
                 "size = 16\ncount = 6\nbase_seed = 11\n"),
      "o.toml", ".");
  const RunSummary run = runExperiment(config, options(dir / "r.sqlite"));
  EXPECT_EQ(run.optima_computed, 6u);
  EXPECT_EQ(run.optima_cached, 6u);
  const auto optima = optimaOf(dir / "r.sqlite");
  EXPECT_EQ(optima.size(), 12u);  // every map of both sets has its optimum
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(optima.at({"again", i}), optima.at({"rect", i}));
  }
}

TEST(OptimumCacheTest, DeterministicWhateverTheThreadCount) {
  TempFolder dir;
  const ExperimentConfig config = parseExperimentConfig(configText(kTwoPlanners), "o.toml", ".");
  (void)runExperiment(config, options(dir / "one.sqlite", 1));
  (void)runExperiment(config, options(dir / "two.sqlite", 2));
  EXPECT_EQ(optimaOf(dir / "one.sqlite"), optimaOf(dir / "two.sqlite"));
}

TEST(OptimumCacheTest, LowerBoundIsNeverAbovePlannersSteps) {
  TempFolder dir;
  const ExperimentConfig config = parseExperimentConfig(
      configText(kTwoPlanners + "[[planners]]\nname = \"mg\"\nplanner = \"max-gain\"\n"
                                "[[planners]]\nname = \"bound\"\nplanner = \"bound\"\n"),
      "o.toml", ".");
  (void)runExperiment(config, options(dir / "r.sqlite"));
  const ResultStore store(dir / "r.sqlite", ResultStore::Mode::ReadOnly);
  const std::string hash = optimumParamsHash(config);
  std::map<std::tuple<std::string, int, int, int>, OptimumRow> optima;
  for (const MapOptimum& m : store.mapOptima(hash)) {
    optima[{m.map_set, m.map_index, m.optimum.start.x, m.optimum.start.y}] = m.optimum;
  }
  ASSERT_EQ(optima.size(), 6u);
  std::size_t checked = 0;
  for (const ResultRow& r : store.results()) {
    ASSERT_TRUE(r.success()) << r.job_key;
    const OptimumRow& o = optima.at({r.map_set, r.map_index, r.start.x, r.start.y});
    ASSERT_TRUE(o.feasible);
    EXPECT_LE(o.lb, o.ub);
    EXPECT_LE(o.lb, r.steps) << r.job_key;
    EXPECT_FALSE(o.limited);
    ++checked;
  }
  EXPECT_EQ(checked, 6u * 4 * 2);
}

}  // namespace
}  // namespace scout::experiment

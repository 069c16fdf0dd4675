// Experiments with H3 models: the `model` key of a planner, its checks and
// errors, the model hash in the job params, per-thread model instances
// (results independent of --jobs). The shipped paper_*.toml configs are the
// designs of scout::paper (tests/paper).
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "experiment_test_support.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/config.hpp"
#include "scout/experiment/jobs.hpp"
#include "scout/experiment/learn_model_files.hpp"
#include "scout/experiment/runner.hpp"
#include "support/job_fingerprint.hpp"

namespace scout::experiment {
namespace {

using testing::TempFolder;
using testing::writeFile;
namespace fs = std::filesystem;

const fs::path kModel = fs::path(SCOUT_SOURCE_DIR) / "models" / "h3_d40_T1.pt";

std::string modelConfig(const std::string& planner_keys, int maps = 2) {
  return "episodes = 1\nbaseline = \"cu\"\n"
         "[[map_sets]]\nname = \"rect\"\ngenerator = \"rectangles\"\nsize = 24\ncount = " +
         std::to_string(maps) +
         "\nbase_seed = 7\n"
         "[[planners]]\nname = \"cu\"\nplanner = \"cost-utility\"\n"
         "[[planners]]\nname = \"h3\"\nplanner = \"paper\"\n" +
         planner_keys;
}

std::pair<std::size_t, std::string> parseFailure(const std::string& text) {
  try {
    parseExperimentConfig(text, "exp.toml", ".", learnModelFiles());
  } catch (const ParseError& e) {
    return {e.line(), e.what()};
  }
  ADD_FAILURE() << "no ParseError for:\n" << text;
  return {0, ""};
}

using scout::testing::fingerprintOf;

TEST(LearnedConfigTest, ModelKeyLoadsTheModelAndDefaultsGammaToOne) {
  // Relative to the source tree (the config's folder has no models/).
  const ExperimentConfig c = parseExperimentConfig(modelConfig("model = \"models/h3_d40_T1.pt\"\n"),
                                                   "exp.toml", "/", learnModelFiles());
  const PlannerSpec& p = c.planners[1];
  EXPECT_EQ(p.config.frontier.evaluator.weights.gamma, 1);
  EXPECT_EQ(p.model.d, 40);
  EXPECT_EQ(p.model.hash.size(), 16u);
  const nlohmann::json params = nlohmann::json::parse(expandJobs(c).back().params);
  EXPECT_EQ(params["planner"]["h3_model"]["fnv1a64"], p.model.hash);
  EXPECT_EQ(params["planner"]["h3_model"]["d"], 40);
  // An explicit gamma wins; the TOML round trip keeps the jobs.
  const ExperimentConfig half =
      parseExperimentConfig(modelConfig("model = \"models/h3_d40_T1.pt\"\ngamma = 0.5\nd = 40\n"),
                            "exp.toml", "/", learnModelFiles());
  EXPECT_EQ(half.planners[1].config.frontier.evaluator.weights.gamma, 0.5);
  const ExperimentConfig back =
      parseExperimentConfig(configToToml(half), "back.toml", "/", learnModelFiles());
  EXPECT_EQ(fingerprintOf(back), fingerprintOf(half));
}

TEST(LearnedConfigTest, AModelThePlannerWouldIgnoreIsRefused) {
  // The registry gives cost-utility no H3 weight for a model: without an
  // explicit gamma the model would be loaded and never read.
  std::string text = modelConfig("");
  text.replace(text.find("planner = \"paper\""), 17, "planner = \"cost-utility\"");
  const auto [line, what] = parseFailure(text + "model = \"models/h3_d40_T1.pt\"\n");
  EXPECT_EQ(line, 15u);
  EXPECT_NE(what.find("planners[1].model: the \"cost-utility\" planner reads no model by default"),
            std::string::npos)
      << what;
  // With an explicit gamma it is the user's choice, also gamma = 0.
  const ExperimentConfig c = parseExperimentConfig(
      text + "model = \"models/h3_d40_T1.pt\"\ngamma = 0\n", "exp.toml", "/", learnModelFiles());
  EXPECT_EQ(c.planners[1].config.frontier.evaluator.weights.gamma, 0);
  EXPECT_EQ(c.planners[1].model.d, 40);
}

TEST(LearnedConfigTest, ModelErrorsNameTheKeyAndLine) {
  // The second planner table is on lines 12 to 14; the keys under test follow.
  const auto [missing_line, missing] = parseFailure(modelConfig("model = \"no/such.pt\"\n"));
  EXPECT_EQ(missing_line, 15u);
  EXPECT_NE(missing.find("planners[1].model: no such model file"), std::string::npos) << missing;
  EXPECT_NE(missing.find("no/such.pt"), std::string::npos) << missing;

  const auto [d_line, d] = parseFailure(modelConfig("model = \"models/h3_d40_T1.pt\"\nd = 20\n"));
  EXPECT_EQ(d_line, 16u);
  EXPECT_NE(d.find("planners[1].d: expected the state size of the model"), std::string::npos) << d;
  EXPECT_NE(d.find("d = 40"), std::string::npos) << d;

  const auto [gamma_line, gamma] = parseFailure(modelConfig("gamma = 1\n"));
  EXPECT_EQ(gamma_line, 15u);
  EXPECT_NE(gamma.find("planners[1].gamma: expected 0 without an H3 model"), std::string::npos)
      << gamma;

  const auto [alone_line, alone] = parseFailure(modelConfig("d = 40\n"));
  EXPECT_EQ(alone_line, 15u);
  EXPECT_NE(alone.find("planners[1].d"), std::string::npos) << alone;

  TempFolder dir;
  writeFile(dir / "broken.pt", "not a model");
  const auto [broken_line, broken] =
      parseFailure(modelConfig("model = \"" + (dir / "broken.pt").string() + "\"\n"));
  EXPECT_EQ(broken_line, 15u);
  EXPECT_NE(broken.find("planners[1].model: "), std::string::npos) << broken;
}

TEST(LearnedConfigTest, TheLearnedPlannerTakesTheShippedModelUnlessOneIsNamed) {
  // As `scout run --planner learned` does; the jobs are those of a config that
  // names the shipped file.
  std::string text = modelConfig("");
  text.replace(text.find("planner = \"paper\""), 17, "planner = \"learned\"");
  const ExperimentConfig implicit = parseExperimentConfig(text, "exp.toml", "/", learnModelFiles());
  EXPECT_EQ(implicit.planners[1].model.path.filename(), "cost_to_go.json");
  EXPECT_EQ(implicit.planners[1].model.hash.size(), 16u);
  const ExperimentConfig named = parseExperimentConfig(
      text + "model = \"models/cost_to_go.json\"\n", "exp.toml", "/", learnModelFiles());
  EXPECT_EQ(fingerprintOf(implicit), fingerprintOf(named));
  EXPECT_EQ(expandJobs(implicit).back().params, expandJobs(named).back().params);
}

TEST(LearnedConfigTest, ResultsDoNotDependOnTheThreadCount) {
  TempFolder dir;
  const ExperimentConfig c = parseExperimentConfig(
      modelConfig("model = \"models/h3_d40_T1.pt\"\n", 3), "exp.toml", "/", learnModelFiles());
  std::vector<std::vector<ResultRow>> results;
  for (const int jobs : {1, 2}) {
    RunOptions o;
    o.models = &learnModelFiles();
    o.db = dir / ("j" + std::to_string(jobs) + ".sqlite");
    o.jobs = jobs;
    o.progress = ProgressStyle::None;
    EXPECT_EQ(runExperiment(c, o).ran, 6u);
    results.push_back(ResultStore(o.db, ResultStore::Mode::ReadOnly).results());
    std::sort(results.back().begin(), results.back().end(),
              [](const ResultRow& a, const ResultRow& b) { return a.job_key < b.job_key; });
  }
  ASSERT_EQ(results[0].size(), results[1].size());
  for (std::size_t i = 0; i < results[0].size(); ++i) {
    EXPECT_EQ(results[0][i].job_key, results[1][i].job_key);
    EXPECT_EQ(results[0][i].steps, results[1][i].steps) << results[0][i].job_key;
    EXPECT_EQ(results[0][i].decisions, results[1][i].decisions) << results[0][i].job_key;
  }
}

}  // namespace
}  // namespace scout::experiment

namespace scout::experiment {
namespace {

// The two DungeonMaps configs: the dev part of the shared folder at a quarter
// and at the published resolution, every start at the marker, the literature's
// end rule scaled to the cells.
TEST(DungeonConfigs, QuarterAndFullResolutionReadTheDevPartWithMarkerStarts) {
  const fs::path dir = fs::path(SCOUT_SOURCE_DIR) / "configs";
  const ExperimentConfig quarter =
      loadExperimentConfig(dir / "dungeon_dev.toml", learnModelFiles());
  const ExperimentConfig full =
      loadExperimentConfig(dir / "dungeon_full_dev.toml", learnModelFiles());
  EXPECT_EQ(quarter.world.done_unexplored, 16);
  EXPECT_EQ(full.world.done_unexplored, 250);
  EXPECT_EQ(quarter.world.sensor.laser.range, 20);
  EXPECT_EQ(full.world.sensor.laser.range, 80);
  for (const ExperimentConfig* c : {&quarter, &full}) {
    EXPECT_EQ(c->world.start, StartPolicy::Marker);
    const MapSetSpec& set = c->map_sets.front();
    ASSERT_FALSE(set.files.empty());
    for (const fs::path& f : set.files) {
      EXPECT_EQ(fileSplitOf(f.filename().string()), FileSplit::Development) << f;
    }
    const std::vector<Job> jobs = expandJobs(*c);
    const JobMap map = buildJobMap(*c, jobs.front());
    EXPECT_EQ(map.truth.width(), c == &full ? 640 : 160);
    EXPECT_EQ(map.truth.height(), c == &full ? 480 : 120);
    ASSERT_TRUE(map.marked_start.has_value());
    EXPECT_EQ(jobStart(*c, jobs.front(), map.truth, map.marked_start), map.marked_start);
    EXPECT_EQ(map.truth(*map.marked_start), CellState::Free);
  }
}

}  // namespace
}  // namespace scout::experiment

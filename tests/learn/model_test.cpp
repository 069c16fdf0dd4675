#include "scout/learn/model.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "scout/core/error.hpp"
#include "scout/learn/state.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "support/temp_dir.hpp"

namespace scout::learn {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(SCOUT_LEARN_TEST_DATA);

fs::path tempDir(const std::string& name) {
  const fs::path dir = scout::testing::processTempDir() / "model" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// The three inputs of scripts/make_torchscript_fixture.py.
std::vector<float> fixtureInputs() {
  std::vector<float> x(3 * kStateValues, 0.0F);
  for (std::size_t i = 0; i < kStateValues; ++i) {
    x[kStateValues + i] = 1.0F;
    x[2 * kStateValues + i] = i % 7 == 0 ? 1.0F : 0.0F;
  }
  return x;
}

TEST(Model, LoadsATorchScriptFixtureAndMatchesPython) {
  auto model = loadModel(kData / "tiny_torchscript.pt", {40, 1});
  EXPECT_EQ(model->kind(), "torchscript");
  EXPECT_EQ(model->d(), 40);
  std::ifstream in(kData / "tiny_torchscript.expected.json");
  const auto expected = nlohmann::json::parse(in)["outputs"].get<std::vector<double>>();
  std::vector<double> out(3);
  model->predictStates(fixtureInputs(), out);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(out[i], expected[i], 1e-4) << i;
}

TEST(Model, PredictsAWholeDecisionInOneBatch) {
  auto model = loadModel(kData / "tiny_torchscript.pt", {0, 1});
  const OccupancyGrid truth(30, 30, CellState::Free);
  Belief belief(30, 30);
  belief.scan(truth, {15, 15}, Footprint(SensorModel{}));
  PlannerConfig config = defaultPlannerConfig("paper");
  config.frontier.evaluator.weights.gamma = 1;
  auto planner = makePlanner(config, SensorModel{}, {.h3 = model.get()});
  Rng rng(1);
  const Decision d = planner->decide(PlanningContext{belief, {15, 15}, rng});
  ASSERT_GE(d.candidates.size(), 2U);
  std::vector<float> states(d.candidates.size() * kStateValues);
  for (std::size_t i = 0; i < d.candidates.size(); ++i) {
    extractState(belief, d.candidates[i], 40,
                 std::span<float>(states.data() + i * kStateValues, kStateValues));
  }
  std::vector<double> direct(d.candidates.size());
  model->predictStates(states, direct);
  for (std::size_t i = 0; i < d.candidates.size(); ++i) {
    EXPECT_DOUBLE_EQ(d.candidates[i].h3, direct[i]);
  }
}

TEST(Model, RejectsMissingCorruptAndMismatchedFiles) {
  EXPECT_NE(messageOf([] { loadModel("/nonexistent/model.pt"); }).find("no such file"),
            std::string::npos);
  // d of the card differs from the planner's.
  const std::string mismatch = messageOf([] { loadModel(kData / "tiny_torchscript.pt", {20, 1}); });
  EXPECT_NE(mismatch.find("d = 40"), std::string::npos) << mismatch;
  EXPECT_NE(mismatch.find("d = 20"), std::string::npos) << mismatch;
  const fs::path dir = tempDir("bad");
  // No card: d must be given.
  fs::copy_file(kData / "tiny_torchscript.pt", dir / "nocard.pt");
  EXPECT_NE(messageOf([&] { loadModel(dir / "nocard.pt"); }).find("no card"), std::string::npos);
  EXPECT_EQ(loadModel(dir / "nocard.pt", {30, 1})->d(), 30);
  // Corrupt file.
  std::ofstream(dir / "junk.pt") << "this is not a model";
  std::ofstream(dir / "junk.card.json") << R"({"format": "torchscript", "d": 40})";
  EXPECT_NE(messageOf([&] { loadModel(dir / "junk.pt"); }).find("cannot be loaded"),
            std::string::npos);
  // A scout card on a TorchScript file.
  fs::copy_file(kData / "tiny_torchscript.pt", dir / "wrong.pt");
  std::ofstream(dir / "wrong.card.json")
      << R"({"format": "scout-cnn", "d": 40, "architecture": {"channels": [8, 16, 16], "hidden": 32}})";
  EXPECT_NE(messageOf([&] { loadModel(dir / "wrong.pt"); }).find("cannot be loaded"),
            std::string::npos);
  // A card that is not JSON.
  fs::copy_file(kData / "tiny_torchscript.pt", dir / "badcard.pt");
  std::ofstream(dir / "badcard.card.json") << "{";
  EXPECT_THROW(loadModel(dir / "badcard.pt"), ParseError);
}

}  // namespace
}  // namespace scout::learn

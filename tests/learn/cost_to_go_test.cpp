// The cost-to-go features and model: the fast paths against the plain ones on
// recorded decisions, and malformed model files.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/episode/episode.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/learn/cost_to_go_features.hpp"
#include "scout/learn/cost_to_go_model.hpp"
#include "scout/planner/planner_registry.hpp"
#include "support/temp_dir.hpp"

namespace scout::learn {
namespace {

namespace fs = std::filesystem;

// Calls `check` at every decision of a cost-utility episode.
class DecisionTap final : public EpisodeObserver {
 public:
  using Check = std::function<void(const Belief&, const Decision&)>;
  explicit DecisionTap(Check check) : check_(std::move(check)) {}
  void onDecision(const Decision& d, const Belief& b, Cell, std::int64_t) override {
    if (!d.candidates.empty()) check_(b, d);
  }

 private:
  Check check_;
};

void forEachDecision(int width, int height, std::uint64_t seed, const DecisionTap::Check& check) {
  RandomRectanglesParams g;
  g.width = width;
  g.height = height;
  const OccupancyGrid truth = generateRandomRectangles(g, seed);
  const Cell start = *drawStartCell(truth, startCellSeed(seed));
  auto planner = makePlanner(defaultPlannerConfig("cost-utility"), SensorModel{});
  DecisionTap tap(check);
  EpisodeParams ep;
  ep.seed = seed;
  runEpisode(truth, start, *planner, ep, &tap);
}

TEST(CostToGoFeatures, FastEqualsReferenceOnRecordedDecisions) {
  CostToGoFeatures fast;
  std::size_t decisions = 0;
  for (const auto& [w, h] : {std::pair{50, 50}, std::pair{37, 61}, std::pair{6, 5}}) {
    forEachDecision(w, h, 17, [&](const Belief& b, const Decision& d) {
      std::vector<float> a(d.candidates.size() * kCostToGoFeatures);
      std::vector<float> r(a.size());
      fast.compute(b, d.candidates, a);
      referenceCostToGoFeatures(b, d.candidates, r);
      ASSERT_EQ(a, r) << w << " x " << h;
      ++decisions;
    });
  }
  EXPECT_GT(decisions, 20U);
}

TEST(CostToGoFeatures, ViewsLeftOutAreZeroAndTheRestUnchanged) {
  constexpr int kViewSize = 2 * kCostToGoViewSide * kCostToGoViewSide;
  CostToGoFeatures full, part;
  std::size_t decisions = 0;
  forEachDecision(50, 50, 29, [&](const Belief& b, const Decision& d) {
    std::vector<float> all(d.candidates.size() * kCostToGoFeatures);
    full.compute(b, d.candidates, all);
    for (int subset = 0; subset < 8; ++subset) {
      const CostToGoViews views{{(subset & 1) != 0, (subset & 2) != 0, (subset & 4) != 0}};
      std::vector<float> some(all.size(), -1.0f);
      part.compute(b, d.candidates, some, views);
      for (std::size_t i = 0; i < d.candidates.size(); ++i) {
        for (int k = 0; k < kCostToGoFeatures; ++k) {
          const std::size_t at = i * kCostToGoFeatures + static_cast<std::size_t>(k);
          const bool kept = k < kCostToGoScalars || views.view[(k - kCostToGoScalars) / kViewSize];
          ASSERT_EQ(some[at], kept ? all[at] : 0.0f) << "subset " << subset << ", feature " << k;
        }
      }
    }
    ++decisions;
  });
  EXPECT_GT(decisions, 10U);
}

TEST(CostToGoFeatures, ViewsOfInputsNamesTheViewsHoldingThem) {
  constexpr int kViewSize = 2 * kCostToGoViewSide * kCostToGoViewSide;
  const std::vector<int> scalars_only{0, 3, 7};
  EXPECT_FALSE(viewsOfInputs(scalars_only).any());
  const std::vector<int> local_and_global{1, kCostToGoScalars, kCostToGoFeatures - 1};
  const CostToGoViews v = viewsOfInputs(local_and_global);
  EXPECT_TRUE(v.view[0]);
  EXPECT_FALSE(v.view[1]);
  EXPECT_TRUE(v.view[2]);
  const std::vector<int> middle{kCostToGoScalars + kViewSize};
  EXPECT_TRUE(viewsOfInputs(middle).view[1]);
  EXPECT_FALSE(viewsOfInputs(middle).view[0]);
}

// A model with seeded random weights, written as scripts/train_cost_to_go.py would.
fs::path writeRandomModel(const fs::path& dir, std::uint64_t seed) {
  Rng rng(seed);
  nlohmann::json j;
  j["format"] = kCostToGoFormat;
  j["version"] = 1;
  j["features"] = kCostToGoFeatures;
  std::vector<float> mean, sd;
  for (int k = 0; k < kCostToGoFeatures; ++k) {
    mean.push_back(static_cast<float>(rng.uniformReal(0, 0.5)));
    sd.push_back(static_cast<float>(rng.uniformReal(0.1, 1)));
  }
  j["input_mean"] = mean;
  j["input_std"] = sd;
  int inputs = kCostToGoFeatures;
  for (const int outputs : {16, 8, 1}) {
    std::vector<std::vector<float>> weight(static_cast<std::size_t>(outputs));
    for (auto& row : weight) {
      for (int k = 0; k < inputs; ++k)
        row.push_back(static_cast<float>(rng.uniformReal(-0.3, 0.3)));
    }
    std::vector<float> bias;
    for (int o = 0; o < outputs; ++o)
      bias.push_back(static_cast<float>(rng.uniformReal(-0.1, 0.1)));
    j["layers"].push_back({{"weight", weight}, {"bias", bias}});
    inputs = outputs;
  }
  j["output_scale"] = 40.0;
  j["output_shift"] = 2.0;
  j["card"] = {{"test", true}};
  fs::create_directories(dir);
  const fs::path path = dir / "model.json";
  std::ofstream(path) << j.dump();
  return path;
}

class CostToGoModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = std::make_unique<scout::testing::TempDir>("ctg");
    dir_ = tmp_->path() / "test";
  }
  void TearDown() override { tmp_.reset(); }
  std::unique_ptr<scout::testing::TempDir> tmp_;
  fs::path dir_;
};

TEST_F(CostToGoModelTest, FastInferenceEqualsThePlainReference) {
  const auto model = CostToGoModel::load(writeRandomModel(dir_, 3));
  std::size_t decisions = 0;
  double largest = 0;
  forEachDecision(50, 50, 23, [&](const Belief& b, const Decision& d) {
    std::vector<double> fast(d.candidates.size()), plain(d.candidates.size());
    model->predict(b, d.candidates, fast);
    model->referencePredict(b, d.candidates, plain);
    for (std::size_t i = 0; i < fast.size(); ++i) {
      largest = std::max(largest, std::abs(plain[i]));
      ASSERT_NEAR(fast[i], plain[i], 1e-3 * (1 + std::abs(plain[i])));
    }
    ++decisions;
  });
  EXPECT_GT(decisions, 10U);
  EXPECT_GT(largest, 1.0);  // the outputs are not all near zero
}

TEST(ShippedCostToGoModel, FastInferenceEqualsThePlainReference) {
  const fs::path shipped = fs::path(SCOUT_SOURCE_DIR) / "models" / "cost_to_go.json";
  ASSERT_TRUE(isCostToGoModelFile(shipped)) << shipped;
  const auto model = CostToGoModel::load(shipped);
  std::size_t decisions = 0;
  std::size_t differ = 0;  // decisions where the model's ranking is not constant
  forEachDecision(60, 45, 31, [&](const Belief& b, const Decision& d) {
    std::vector<double> fast(d.candidates.size()), plain(d.candidates.size());
    model->predict(b, d.candidates, fast);
    model->referencePredict(b, d.candidates, plain);
    for (std::size_t i = 0; i < fast.size(); ++i) {
      ASSERT_NEAR(fast[i], plain[i], 1e-3 * (1 + std::abs(plain[i])));
    }
    differ += *std::max_element(fast.begin(), fast.end()) >
              *std::min_element(fast.begin(), fast.end()) + 1;
    ++decisions;
  });
  EXPECT_GT(decisions, 10U);
  EXPECT_GT(differ, decisions / 2);
}

TEST_F(CostToGoModelTest, MalformedFilesNameTheKey) {
  const fs::path good = writeRandomModel(dir_, 4);
  EXPECT_TRUE(isCostToGoModelFile(good));
  nlohmann::json j = nlohmann::json::parse(std::ifstream(good));
  const auto expectError = [&](const nlohmann::json& bad, const std::string& key) {
    const fs::path path = dir_ / "bad.json";
    std::ofstream(path) << bad.dump();
    try {
      CostToGoModel::load(path);
      ADD_FAILURE() << "no error for " << key;
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
  };
  nlohmann::json bad = j;
  bad["input_mean"].erase(0);
  expectError(bad, "input_mean");
  bad = j;
  bad["layers"][1]["bias"] = "x";
  expectError(bad, "layers[1].bias");
  bad = j;
  bad["layers"].erase(2);
  expectError(bad, "last layer");
  bad = j;
  bad["input_std"][5] = 0;
  expectError(bad, "input_std");
  bad = j;
  bad["features"] = 10;
  expectError(bad, "features");
  std::ofstream(dir_ / "broken.json") << "{\"format\": \"scout-ctg\", ";
  EXPECT_THROW(CostToGoModel::load(dir_ / "broken.json"), ParseError);
  EXPECT_FALSE(isCostToGoModelFile(dir_ / "broken.json"));
}

// Inputs from fuzzing (fuzz/regressions/cost_to_go_model/): keys of the wrong
// JSON type, numbers beyond float's range and numbers beyond double's range
// (nlohmann's out_of_range while parsing) are ParseErrors naming the file, not
// nlohmann::json exceptions or undefined float conversions.
TEST_F(CostToGoModelTest, MistypedKeysAndHugeNumbersAreParseErrors) {
  const fs::path dir = fs::path(SCOUT_SOURCE_DIR) / "fuzz" / "regressions" / "cost_to_go_model";
  for (const char* name : {"format_number.json", "version_string.json", "layer_not_object.json",
                           "weight_beyond_float.json", "number_overflow.json"}) {
    try {
      CostToGoModel::load(dir / name);
      ADD_FAILURE() << "no error for " << name;
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace scout::learn

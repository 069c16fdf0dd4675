// The cost-to-go features and model: the fast paths against the plain ones on
// recorded decisions, and malformed model files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
#include "scout/rollout/planner_factory.hpp"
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

// Gains scaled for another sensor: the fast path still equals the reference,
// and the gain features are the unscaled ones times the scale (up to float
// rounding), while no other feature moves.
TEST(CostToGoFeatures, AGainScaleScalesTheGainsAndNothingElse) {
  CostToGoFeatures fast;
  CostToGoFeatures plain;
  EXPECT_EQ(plain.gainScale(), 1.0);
  fast.setGainScale(0.25);
  EXPECT_THROW(fast.setGainScale(0), ParameterError);
  std::size_t decisions = 0;
  forEachDecision(40, 40, 5, [&](const Belief& b, const Decision& d) {
    const std::size_t n = d.candidates.size();
    std::vector<float> a(n * kCostToGoFeatures), r(a.size()), u(a.size());
    fast.compute(b, d.candidates, a);
    referenceCostToGoFeatures(b, d.candidates, r, 0.25);
    plain.compute(b, d.candidates, u);
    ASSERT_EQ(a, r);
    for (std::size_t i = 0; i < n; ++i) {
      const float* x = &a[i * kCostToGoFeatures];
      const float* y = &u[i * kCostToGoFeatures];
      EXPECT_NEAR(x[0], 0.25f * y[0], 1e-6f);
      EXPECT_NEAR(x[392], 0.25f * y[392], 1e-6f);
      for (int k = 1; k < kCostToGoFeatures; ++k) {
        if (k == 392 || k == 394 || k == 395) continue;  // the gains and u = gain - 15 h2
        ASSERT_EQ(x[k], y[k]) << "feature " << k;
      }
    }
    ++decisions;
  });
  EXPECT_GT(decisions, 10U);
}

// Unknown regions of every shape (arms that meet lower down, spirals, single
// cells) from random beliefs: the run-based labelling of the fast path and the
// reference's flood fill per candidate give the same pockets (400, 401).
TEST(CostToGoFeatures, PocketsOfTangledUnknownRegionsMatchTheFloodFill) {
  const Footprint one_cell(SensorModel{SensorShape::Square, 0, false});
  CostToGoFeatures fast;
  std::int64_t pockets = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng(seed);
    const int w = static_cast<int>(rng.uniformInt(1, 40));
    const int h = static_cast<int>(rng.uniformInt(1, 40));
    const double known = rng.uniformReal(0.2, 0.7);
    const OccupancyGrid truth(w, h, CellState::Free);
    Belief belief(w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (rng.uniform01() < known) belief.scan(truth, Cell{x, y}, one_cell);
      }
    }
    std::vector<std::uint32_t> unknown;
    for (std::size_t i = 0; i < belief.mask().size(); ++i) {
      if (belief.mask()[i] == 0) unknown.push_back(static_cast<std::uint32_t>(i));
    }
    std::vector<Candidate> candidates(6);
    for (Candidate& c : candidates) {
      c.point = {static_cast<int>(rng.uniformInt(0, w - 1)),
                 static_cast<int>(rng.uniformInt(0, h - 1))};
      c.reachable = true;
      for (const std::uint32_t i : unknown) {
        if (rng.uniform01() < 0.05) c.newly_explored.push_back(i);
      }
    }
    std::vector<float> a(candidates.size() * kCostToGoFeatures), r(a.size());
    fast.compute(belief, candidates, a);
    referenceCostToGoFeatures(belief, candidates, r);
    ASSERT_EQ(a, r) << "seed " << seed << ", " << w << " x " << h;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      pockets += a[i * kCostToGoFeatures + kCostToGoViewFeatures + 8] > 0;
    }
  }
  EXPECT_GT(pockets, 100);
}

// A U of unknown cells: its two arms are separate runs until the row where
// they meet, and a scan of one cell of the left arm leaves the rest of the U.
TEST(CostToGoFeatures, ArmsThatMeetLowerDownAreOnePocket) {
  const Footprint one_cell(SensorModel{SensorShape::Square, 0, false});
  const OccupancyGrid truth(5, 4, CellState::Free);
  Belief belief(5, 4);
  // Unknown: columns 0 and 4 of rows 0 .. 2, and all of row 3 (11 cells).
  for (int y = 0; y < 3; ++y) {
    for (int x = 1; x < 4; ++x) belief.scan(truth, Cell{x, y}, one_cell);
  }
  std::vector<Candidate> c(1);
  c[0].point = {1, 0};
  c[0].reachable = true;
  c[0].newly_explored = {0};  // cell (0, 0)
  std::vector<float> fast(kCostToGoFeatures), reference(fast.size());
  CostToGoFeatures features;
  features.compute(belief, c, fast);
  referenceCostToGoFeatures(belief, c, reference);
  ASSERT_EQ(fast, reference);
  EXPECT_FLOAT_EQ(fast[kCostToGoViewFeatures + 8], static_cast<float>(10 / 1000.0));
}

TEST(CostToGoFeatures, ViewsLeftOutAreZeroAndTheRestUnchanged) {
  constexpr int kViewSize = 2 * kCostToGoViewSide * kCostToGoViewSide;
  CostToGoFeatures full, part;
  std::size_t decisions = 0;
  forEachDecision(50, 50, 29, [&](const Belief& b, const Decision& d) {
    std::vector<float> all(d.candidates.size() * kCostToGoFeatures);
    full.compute(b, d.candidates, all);
    for (int subset = 0; subset < 16; ++subset) {
      const CostToGoViews views{{(subset & 1) != 0, (subset & 2) != 0, (subset & 4) != 0},
                                (subset & 8) != 0};
      std::vector<float> some(all.size(), -1.0f);
      part.compute(b, d.candidates, some, views);
      for (std::size_t i = 0; i < d.candidates.size(); ++i) {
        for (int k = 0; k < kCostToGoFeatures; ++k) {
          const std::size_t at = i * kCostToGoFeatures + static_cast<std::size_t>(k);
          const bool kept =
              k < kCostToGoScalars ||
              (k < kCostToGoViewFeatures ? views.view[(k - kCostToGoScalars) / kViewSize]
                                         : views.decision);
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
  const std::vector<int> local_and_global{1, kCostToGoScalars, kCostToGoViewFeatures - 1,
                                          kCostToGoFeatures - 1};
  const CostToGoViews v = viewsOfInputs(local_and_global);
  EXPECT_TRUE(v.view[0]);
  EXPECT_FALSE(v.view[1]);
  EXPECT_TRUE(v.view[2]);
  EXPECT_TRUE(v.decision);  // kCostToGoFeatures - 1 is the last decision feature
  const std::vector<int> middle{kCostToGoScalars + kViewSize};
  EXPECT_TRUE(viewsOfInputs(middle).view[1]);
  EXPECT_FALSE(viewsOfInputs(middle).view[0]);
  EXPECT_FALSE(viewsOfInputs(middle).decision);
  const std::vector<int> first_decision{kCostToGoViewFeatures};
  EXPECT_TRUE(viewsOfInputs(first_decision).decision);
  EXPECT_FALSE(viewsOfInputs(first_decision).view[2]);
}

// The decision features on a hand-made belief: a 20 x 10 map, explored but
// for a 3 x 3 pocket in the corner (0..2, 0..2) and the columns x >= 15.
TEST(CostToGoFeatures, DecisionFeaturesByHand) {
  const OccupancyGrid truth(20, 10, CellState::Free);
  Belief belief(20, 10);
  const Footprint one_cell(SensorModel{SensorShape::Square, 0, false});
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 15; ++x) {
      if (x > 2 || y > 2) belief.scan(truth, Cell{x, y}, one_cell);
    }
  }
  const auto cell = [](int x, int y) { return static_cast<std::uint32_t>(y * 20 + x); };
  std::vector<Candidate> c(3);
  // 0: scans the whole pocket, 6 steps away.
  c[0].point = {3, 3};
  c[0].reachable = true;
  c[0].path = {{8, 4}, {3, 3}};
  c[0].h1 = 9;
  c[0].h2 = 6;
  for (int y = 0; y <= 2; ++y)
    for (int x = 0; x <= 2; ++x) c[0].newly_explored.push_back(cell(x, y));
  std::sort(c[0].newly_explored.begin(), c[0].newly_explored.end());
  // 1: two cells of the big region (x >= 15, 50 cells), 2 steps away.
  c[1].point = {14, 5};
  c[1].reachable = true;
  c[1].path = {{10, 5}, {14, 5}};
  c[1].h1 = 2;
  c[1].h2 = 2;
  c[1].newly_explored = {cell(15, 5), cell(15, 6)};
  // 2: unreachable, left out of the comparisons.
  c[2].point = {0, 9};
  c[2].h1 = 100;
  std::vector<float> fast(3 * kCostToGoFeatures), reference(fast.size());
  CostToGoFeatures features;
  features.compute(belief, c, fast);
  referenceCostToGoFeatures(belief, c, reference);
  ASSERT_EQ(fast, reference);
  const float* d0 = fast.data() + kCostToGoViewFeatures;
  const float* d1 = d0 + kCostToGoFeatures;
  EXPECT_FLOAT_EQ(d0[0], 0.0f);  // the largest h1 of R
  EXPECT_FLOAT_EQ(d1[0], static_cast<float>(-7 / 100.0));
  EXPECT_FLOAT_EQ(d0[1], static_cast<float>(4 / 100.0));  // 6 steps against 2
  EXPECT_FLOAT_EQ(d1[1], 0.0f);
  // u = h1 - 15 h2: -81 and -28.
  EXPECT_FLOAT_EQ(d0[2], static_cast<float>(-53 / 100.0));
  EXPECT_FLOAT_EQ(d1[2], 0.0f);
  EXPECT_FLOAT_EQ(d0[3], 1.0f);  // the one other candidate of R is better
  EXPECT_FLOAT_EQ(d1[3], 0.0f);
  const double apart = std::hypot(11, 2);
  EXPECT_FLOAT_EQ(d0[4], static_cast<float>(apart / 100.0));
  EXPECT_FLOAT_EQ(d0[5], static_cast<float>((apart - std::hypot(6, 1)) / 100.0));
  EXPECT_FLOAT_EQ(d1[5], static_cast<float>((apart - std::hypot(7, 2)) / 100.0));
  // Candidate 0 leaves nothing of the pocket; candidate 1 leaves 48 of 50 cells.
  EXPECT_FLOAT_EQ(d0[8], 0.0f);
  EXPECT_FLOAT_EQ(d0[9], 0.0f);
  EXPECT_FLOAT_EQ(d1[8], static_cast<float>(48 / 1000.0));
  EXPECT_FLOAT_EQ(d1[9], static_cast<float>(std::log1p(48.0) / 10.0));
  // The 17 x 17 window around (14, 5): columns 6 .. 22 (15 .. 19 inside), rows 0 .. 9
  // inside: 50 unknown cells, minus the 2 scanned.
  EXPECT_FLOAT_EQ(d1[6], static_cast<float>(48 / 289.0));
  // Around (3, 3): the pocket is scanned, columns 15 .. 19 are out of reach (x <= 11).
  EXPECT_FLOAT_EQ(d0[6], 0.0f);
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

// A model of the 392-feature layout (before the decision features) predicts
// what the same network widened with zero weights does.
// The forward pass runs candidates in padded groups of lanes: a batch of any
// size (one, a group less one, several groups) gives each candidate exactly
// what it gets alone.
TEST_F(CostToGoModelTest, EveryBatchSizeGivesEachCandidateItsOwnPrediction) {
  const auto model = CostToGoModel::load(writeRandomModel(dir_, 5));
  Rng rng(11);
  for (const std::size_t n : {1U, 2U, 31U, 32U, 33U, 70U}) {
    std::vector<float> rows(n * kCostToGoFeatures);
    for (float& v : rows) v = static_cast<float>(rng.uniformReal(-1, 1));
    std::vector<double> batch(n);
    model->predictFeatures(rows, batch);
    for (std::size_t i = 0; i < n; ++i) {
      double alone = 0;
      model->predictFeatures(
          std::span<const float>(rows).subspan(i * kCostToGoFeatures, kCostToGoFeatures),
          std::span<double>(&alone, 1));
      ASSERT_EQ(batch[i], alone) << "batch of " << n << ", candidate " << i;
    }
  }
}

TEST_F(CostToGoModelTest, OlderLayoutReadsTheFirst392Features) {
  const fs::path wide = writeRandomModel(dir_, 5);
  nlohmann::json j = nlohmann::json::parse(std::ifstream(wide));
  for (int k = kCostToGoViewFeatures; k < kCostToGoFeatures; ++k) {
    for (auto& row : j["layers"][0]["weight"]) row[static_cast<std::size_t>(k)] = 0.0;
  }
  std::ofstream(dir_ / "wide.json") << j.dump();
  j["features"] = kCostToGoViewFeatures;
  for (const char* key : {"input_mean", "input_std"}) {
    j[key].erase(j[key].begin() + kCostToGoViewFeatures, j[key].end());
  }
  for (auto& row : j["layers"][0]["weight"])
    row.erase(row.begin() + kCostToGoViewFeatures, row.end());
  std::ofstream(dir_ / "narrow.json") << j.dump();
  const auto a = CostToGoModel::load(dir_ / "wide.json");
  const auto b = CostToGoModel::load(dir_ / "narrow.json");
  std::size_t decisions = 0;
  forEachDecision(50, 50, 23, [&](const Belief& belief, const Decision& d) {
    std::vector<double> pa(d.candidates.size()), pb(d.candidates.size()), plain(pa.size());
    a->predict(belief, d.candidates, pa);
    b->predict(belief, d.candidates, pb);
    b->referencePredict(belief, d.candidates, plain);
    ASSERT_EQ(pa, pb);
    for (std::size_t i = 0; i < pb.size(); ++i) {
      ASSERT_NEAR(pb[i], plain[i], 1e-3 * (1 + std::abs(plain[i])));
    }
    ++decisions;
  });
  EXPECT_GT(decisions, 10U);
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

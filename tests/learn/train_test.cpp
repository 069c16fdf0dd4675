#include "scout/learn/train.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "scout/core/error.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/learn/model.hpp"
#include "scout/learn/state.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "support/temp_dir.hpp"

namespace scout::learn {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const fs::path dir = scout::testing::processTempDir() / "train" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A tiny dataset from the real pipeline: 20 x 20 maps, d = 16, T = 1.
const fs::path& tinyDataset() {
  static const fs::path dir = [] {
    const fs::path d = tempDir("data") / "tiny";
    DatasetParams p;
    RandomRectanglesParams g;
    g.width = g.height = 20;
    g.max_obstacle_size = 4;
    p.generator = g;
    p.maps = 12;
    p.d = 16;
    p.every = 1;
    p.jobs = 2;
    generateDataset(p, d);
    return d;
  }();
  return dir;
}

TrainParams tinyTraining() {
  TrainParams t;
  t.arch.channels = {4};
  t.arch.hidden = 16;
  t.epochs = 12;
  t.patience = 4;
  t.batch = 32;
  t.learning_rate = 3e-3;
  t.val_fraction = 0.25;
  t.seed = 3;
  return t;
}

// Real states from the pipeline, relabelled with a function of the state (the
// unexplored pixels of temp_mask in the central 20 x 20 block, divided by 10):
// the trainer must learn it far better than predicting the mean. (The oracle's
// own labels are much noisier from a local window; see the next test.)
TEST(Train, LearnsFarBetterThanPredictingTheMean) {
  Dataset data = loadDataset(tinyDataset());
  std::vector<float> state(kStateValues);
  for (std::size_t i = 0; i < data.size(); ++i) {
    unpackState(std::span<const std::uint8_t>(data.states.data() + i * kPackedStateBytes,
                                              kPackedStateBytes),
                state);
    int unexplored = 0;
    for (int y = 15; y < 35; ++y)
      for (int x = 15; x < 35; ++x)
        unexplored += state[static_cast<std::size_t>(y * kStateSide + x)] == 0;
    data.labels[i] = static_cast<float>(unexplored) / 10.0F;
  }
  const fs::path out = tempDir("synthetic") / "tiny.pt";
  TrainParams t = tinyTraining();
  t.epochs = 15;
  const TrainResult r = trainModel(data, tinyDataset(), t, out);
  EXPECT_LT(r.val_mse, 0.2 * r.val_mse_of_mean)
      << "val MSE " << r.val_mse << ", predicting the mean " << r.val_mse_of_mean;
}

TEST(Train, OracleLabelsBeatTheMeanAndTheCardMatches) {
  const Dataset data = loadDataset(tinyDataset());
  const fs::path out = tempDir("model") / "tiny.pt";
  int epochs = 0;
  const TrainResult r =
      trainModel(data, tinyDataset(), tinyTraining(), out, [&](const EpochReport&) { ++epochs; });
  EXPECT_EQ(epochs, r.epochs_run);
  EXPECT_EQ(r.val_maps, 3U);
  EXPECT_GT(r.val_samples, 0U);
  EXPECT_LT(r.val_mse, r.val_mse_of_mean)
      << "val MSE " << r.val_mse << ", predicting the mean " << r.val_mse_of_mean;

  // The card says what the model is, and the loader agrees with the trainer.
  std::ifstream in(modelCardPath(out));
  const auto card = nlohmann::json::parse(in);
  EXPECT_EQ(card["format"], "scout-cnn");
  EXPECT_EQ(card["d"], 16);
  EXPECT_EQ(card["T"], 1);
  EXPECT_EQ(card["data"]["card_hash"], data.card_hash);
  EXPECT_DOUBLE_EQ(card["metrics"]["val_mse"].get<double>(), r.val_mse);
  auto model = loadModel(out, {16, 1});
  EXPECT_EQ(model->kind(), "scout-cnn");
  EXPECT_THROW(loadModel(out, {40, 1}), Error);

  // Its validation MSE, recomputed through the inference path.
  const std::set<int> val(card["data"]["val_map_ids"].begin(), card["data"]["val_map_ids"].end());
  std::vector<float> state(kStateValues);
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (!val.count(data.map_ids[i])) continue;
    unpackState(std::span<const std::uint8_t>(data.states.data() + i * kPackedStateBytes,
                                              kPackedStateBytes),
                state);
    double y = 0;
    model->predictStates(state, std::span<double>(&y, 1));
    sum += (y - data.labels[i]) * (y - data.labels[i]);
    ++n;
  }
  EXPECT_NEAR(sum / static_cast<double>(n), r.val_mse, 1e-3 * r.val_mse);
}

TEST(Train, IsDeterministicForASeed) {
  const Dataset data = loadDataset(tinyDataset());
  TrainParams t = tinyTraining();
  t.epochs = 2;
  const fs::path dir = tempDir("determinism");
  const TrainResult a = trainModel(data, tinyDataset(), t, dir / "a.pt");
  const TrainResult b = trainModel(data, tinyDataset(), t, dir / "b.pt");
  EXPECT_EQ(a.val_mse, b.val_mse);
  EXPECT_EQ(a.train_mse, b.train_mse);
  t.seed = 4;
  const TrainResult c = trainModel(data, tinyDataset(), t, dir / "c.pt");
  EXPECT_NE(a.val_mse, c.val_mse);
}

TEST(Train, RejectsBadParameters) {
  TrainParams t;
  t.epochs = 0;
  EXPECT_THROW(t.validate(), ParameterError);
  t = TrainParams{};
  t.val_fraction = 1;
  EXPECT_THROW(t.validate(), ParameterError);
  t = TrainParams{};
  t.arch.channels[0] = 0;
  EXPECT_THROW(t.validate(), ParameterError);
  t = TrainParams{};
  t.arch.channels = {8, 16, 16};  // three convolutions are the strided layout's
  EXPECT_THROW(t.validate(), ParameterError);
  t.arch.name = kStridedCnn;
  EXPECT_NO_THROW(t.validate());
  t.arch.name = "scout-cnn-v9";
  EXPECT_THROW(t.validate(), ParameterError);
}

// The pooled layout's own forward pass (what the planner runs) gives
// libtorch's outputs on the states of real decisions, for a trained model.
TEST(Train, PooledForwardPassMatchesLibtorch) {
  const Dataset data = loadDataset(tinyDataset());
  TrainParams t = tinyTraining();
  t.epochs = 2;
  const fs::path out = tempDir("fast") / "tiny.pt";
  trainModel(data, tinyDataset(), t, out);
  auto model = loadModel(out, {16, 1});
  const OccupancyGrid truth = generateRandomRectangles(RandomRectanglesParams{}, 5);
  PlannerConfig config = defaultPlannerConfig("paper");
  config.frontier.evaluator.weights.gamma = 1;
  auto planner = makePlanner(config, SensorModel{}, {.h3 = model.get()});
  Rng rng(2);
  Belief belief(truth.width(), truth.height());
  Cell at = *drawStartCell(truth, 5);
  std::size_t compared = 0;
  for (int decision = 0; decision < 20; ++decision) {
    belief.scan(truth, at, Footprint(SensorModel{}));
    const Decision d = planner->decide(PlanningContext{belief, at, rng});
    if (d.candidates.empty()) break;
    std::vector<float> states(d.candidates.size() * kStateValues);
    for (std::size_t i = 0; i < d.candidates.size(); ++i) {
      extractState(belief, d.candidates[i], 16,
                   std::span<float>(states.data() + i * kStateValues, kStateValues));
    }
    std::vector<double> reference(d.candidates.size());
    model->predictStates(states, reference);
    for (std::size_t i = 0; i < d.candidates.size(); ++i) {
      EXPECT_NEAR(d.candidates[i].h3, reference[i], 1e-4 * (1 + std::abs(reference[i])));
      ++compared;
    }
    at = d.candidates[d.chosen].point;
  }
  EXPECT_GT(compared, 50U);
}

// The strided layout (scout-cnn-v1) still trains, and loads into libtorch.
TEST(Train, StridedLayoutTrainsAndLoads) {
  const Dataset data = loadDataset(tinyDataset());
  TrainParams t = tinyTraining();
  t.arch.name = kStridedCnn;
  t.arch.channels = {4, 8, 8};
  t.epochs = 2;
  const fs::path out = tempDir("strided") / "tiny.pt";
  const TrainResult r = trainModel(data, tinyDataset(), t, out);
  std::ifstream in(modelCardPath(out));
  const auto card = nlohmann::json::parse(in);
  EXPECT_EQ(card["architecture"]["name"], kStridedCnn);
  EXPECT_EQ(card["architecture"]["channels"], nlohmann::json({4, 8, 8}));
  auto model = loadModel(out, {16, 1});
  std::vector<float> state(kStateValues, 0.0F);
  double y = 0;
  model->predictStates(state, std::span<double>(&y, 1));
  EXPECT_TRUE(std::isfinite(y));
  EXPECT_GT(r.parameters, 0U);

  // Weights of one layout under a card of the other are refused when loading.
  TrainParams pooled = tinyTraining();
  pooled.epochs = 1;
  const fs::path pooled_out = tempDir("pooled") / "tiny.pt";
  trainModel(data, tinyDataset(), pooled, pooled_out);
  const fs::path mixed = tempDir("mixed");
  fs::copy_file(out, mixed / "strided.pt");
  fs::copy_file(modelCardPath(pooled_out), mixed / "strided.card.json");
  fs::copy_file(pooled_out, mixed / "pooled.pt");
  fs::copy_file(modelCardPath(out), mixed / "pooled.card.json");
  for (const char* name : {"strided.pt", "pooled.pt"}) {
    try {
      loadModel(mixed / name, {16, 1});
      ADD_FAILURE() << name << " loaded under the other layout's card";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("cannot be loaded"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace scout::learn

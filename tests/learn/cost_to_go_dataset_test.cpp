// Cost-to-go datasets: arrays, centred labels, shards and their merge.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "scout/core/error.hpp"
#include "scout/learn/cost_to_go_features.hpp"
#include "scout/learn/dataset.hpp"
#include "scout/learn/npy.hpp"
#include "support/temp_dir.hpp"

namespace scout::learn {
namespace {

namespace fs = std::filesystem;

DatasetParams tinyCostToGo() {
  DatasetParams p;
  RandomRectanglesParams g;
  g.width = g.height = 18;
  g.max_obstacle_size = 4;
  p.generator = g;
  p.maps = 4;
  p.every = 2;
  p.label = DatasetLabel::CostToGo;
  p.planner = defaultPlannerConfig("cost-utility");
  return p;
}

class CostToGoDataset : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = std::make_unique<scout::testing::TempDir>("ctg-dataset");
    root_ = tmp_->path() / "test";
  }
  void TearDown() override { tmp_.reset(); }
  std::unique_ptr<scout::testing::TempDir> tmp_;
  fs::path root_;
};

std::string bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(CostToGoDataset, LabelsAreCentredPerDecision) {
  const DatasetSummary s = generateDataset(tinyCostToGo(), root_ / "all");
  ASSERT_GT(s.samples, 20U);
  const NpyArray features = readNpy(root_ / "all" / "features.npy");
  // as<T>() views the array's bytes, so the arrays are kept.
  const NpyArray label_array = readNpy(root_ / "all" / "labels.npy");
  const NpyArray centred_array = readNpy(root_ / "all" / "centred.npy");
  const NpyArray id_array = readNpy(root_ / "all" / "decision_ids.npy");
  const NpyArray map_array = readNpy(root_ / "all" / "map_ids.npy");
  const auto labels = label_array.as<float>();
  const auto centred = centred_array.as<float>();
  const auto ids = id_array.as<std::int32_t>();
  ASSERT_EQ(features.rows(), s.samples);
  ASSERT_EQ(features.bytes.size(), s.samples * kCostToGoFeatures * sizeof(float));
  std::map<std::int32_t, std::pair<double, int>> sums;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    ASSERT_GT(labels[i], 0.0F);
    sums[ids[i]].first += centred[i];
    ++sums[ids[i]].second;
  }
  for (const auto& [id, sum] : sums) {
    EXPECT_GE(sum.second, 2) << "decision " << id;
    EXPECT_NEAR(sum.first, 0.0, 1e-3 * sum.second) << "decision " << id;
  }
  // Decision ids of different maps never collide.
  const auto maps = map_array.as<std::int32_t>();
  std::map<std::int32_t, std::int32_t> map_of;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const auto [it, fresh] = map_of.emplace(ids[i], maps[i]);
    EXPECT_EQ(it->second, maps[i]);
  }
  // Not a future-return dataset: loadDataset says so.
  EXPECT_THROW(loadDataset(root_ / "all"), ParseError);
}

TEST_F(CostToGoDataset, ShardsMergeIntoTheSameFiles) {
  generateDataset(tinyCostToGo(), root_ / "all");
  std::vector<fs::path> shards;
  for (int i = 1; i <= 3; ++i) {
    DatasetParams p = tinyCostToGo();
    p.shard_index = i;
    p.shard_count = 3;
    shards.push_back(root_ / ("shard" + std::to_string(i)));
    generateDataset(p, shards.back());
    EXPECT_FALSE(fs::exists(shards.back() / "card.json"));
  }
  // A merge that lacks a shard names the missing map and writes nothing final.
  EXPECT_THROW(mergeDatasetShards({shards[0], shards[2]}, root_ / "partial"), Error);
  EXPECT_FALSE(fs::exists(root_ / "partial" / "card.json"));
  mergeDatasetShards(shards, root_ / "merged");
  for (const char* f :
       {"features.npy", "labels.npy", "centred.npy", "decision_ids.npy", "map_ids.npy"}) {
    EXPECT_EQ(bytes(root_ / "all" / f), bytes(root_ / "merged" / f)) << f;
  }
}

TEST_F(CostToGoDataset, RefusesBadParameters) {
  DatasetParams p = tinyCostToGo();
  p.rollout_seeds = 0;
  EXPECT_THROW(generateDataset(p, root_ / "x"), ParameterError);
  p = tinyCostToGo();
  p.planner = defaultPlannerConfig("learned");  // without its model
  EXPECT_THROW(generateDataset(p, root_ / "x"), ParameterError);
  p = tinyCostToGo();
  p.shard_index = 4;
  p.shard_count = 3;
  EXPECT_THROW(generateDataset(p, root_ / "x"), ParameterError);
}

}  // namespace
}  // namespace scout::learn

// Datasets on map files, with the sensors, motion and end rule of `scout run`:
// DungeonMaps files, a laser, the end rule, with_nearest, other rollout bases.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scout/core/data_split.hpp"
#include "scout/core/error.hpp"
#include "scout/core/seed_rules.hpp"
#include "scout/learn/dataset.hpp"
#include "support/temp_dir.hpp"

namespace scout::learn {
namespace {

namespace fs = std::filesystem;

const fs::path kDungeon = fs::path(SCOUT_DATA_DIR) / "dungeon/train";

std::string bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Two development DungeonMaps at an eighth of their resolution (80 x 60), a
// 360-degree laser of range 10, the end rule, cost-utility with the nearest
// frontier's choice recording, nearest rolled out.
DatasetParams dungeonLaser() {
  DatasetParams p;
  p.files = io::listMapFiles(kDungeon, FileSplit::Development, 2);
  p.read.image_rule = io::ImageRule::Dungeon;
  p.read.downsample = 8;
  p.maps = static_cast<int>(p.files.size());
  p.base_seed = 93999901;
  p.label = DatasetLabel::CostToGo;
  p.oracle.sensor.shape = SensorShape::Laser;
  p.oracle.sensor.laser.range = 10;
  p.done_unexplored = 4;
  p.planner = defaultPlannerConfig("cost-utility");
  p.planner.frontier.sampling.with_nearest = true;
  p.rollout_base = defaultPlannerConfig("nearest");
  return p;
}

class DatasetFiles : public ::testing::Test {
 protected:
  scout::testing::TempDir tmp_{"dataset-files"};
};

TEST_F(DatasetFiles, LabelsDungeonMapsWithALaserTheSameForAnyJobs) {
  ASSERT_EQ(dungeonLaser().files.size(), 2U);
  DatasetParams p = dungeonLaser();
  const DatasetSummary one = generateDataset(p, tmp_ / "jobs1");
  p.jobs = 2;
  const DatasetSummary two = generateDataset(p, tmp_ / "jobs2");
  EXPECT_GT(one.samples, 50U);
  EXPECT_EQ(one.samples, two.samples);
  // (card.json differs only by the seconds it took.)
  for (const char* f :
       {"features.npy", "labels.npy", "centred.npy", "decision_ids.npy", "map_ids.npy"}) {
    EXPECT_EQ(bytes(tmp_ / "jobs1" / f), bytes(tmp_ / "jobs2" / f)) << f;
  }
  const auto card = nlohmann::json::parse(bytes(tmp_ / "jobs1" / "card.json"));
  const auto& maps = card.at("maps");
  EXPECT_EQ(maps.at("source"), "files");
  EXPECT_EQ(maps.at("image_rule"), "dungeon");
  EXPECT_EQ(maps.at("downsample"), 8);
  ASSERT_EQ(maps.at("files").size(), 2U);
  for (std::size_t j = 0; j < 2; ++j) {
    const fs::path file = dungeonLaser().files[j];
    EXPECT_EQ(maps.at("files")[j].at("name"), file.filename().string());
    EXPECT_EQ(maps.at("files")[j].at("fnv1a64"), fnv1aHex(bytes(file)));
    EXPECT_EQ(card.at("maps_detail")[j].at("map_seed").get<std::uint64_t>(),
              fileMapSeed(93999901, static_cast<int>(j)));
  }
  EXPECT_EQ(card.at("world").at("sensor"), "laser");
  EXPECT_EQ(card.at("world").at("range"), 10.0);
  EXPECT_EQ(card.at("world").at("done_unexplored"), 4);
  EXPECT_EQ(card.at("planner").at("with_nearest"), true);
  EXPECT_EQ(card.at("rollout").at("base"), "nearest");
  // Resumed: the same parameters find it finished.
  EXPECT_TRUE(generateDataset(dungeonLaser(), tmp_ / "jobs1").already_complete);
}

TEST_F(DatasetFiles, ShardsOfFileMapsMergeIntoTheSameFiles) {
  generateDataset(dungeonLaser(), tmp_ / "all");
  std::vector<fs::path> shards;
  for (int i = 1; i <= 2; ++i) {
    DatasetParams p = dungeonLaser();
    p.shard_index = i;
    p.shard_count = 2;
    shards.push_back(tmp_ / ("shard" + std::to_string(i)));
    generateDataset(p, shards.back());
  }
  mergeDatasetShards(shards, tmp_ / "merged");
  for (const char* f : {"features.npy", "labels.npy", "decision_ids.npy", "map_ids.npy"}) {
    EXPECT_EQ(bytes(tmp_ / "all" / f), bytes(tmp_ / "merged" / f)) << f;
  }
}

TEST_F(DatasetFiles, RefusesEvaluationFilesAndAMismatchedCount) {
  DatasetParams p = dungeonLaser();
  p.files.back() = kDungeon / "144.png";  // an evaluation file (data_split_test.cpp)
  ASSERT_EQ(fileSplitOf("144.png"), FileSplit::Evaluation);
  try {
    generateDataset(p, tmp_ / "x");
    FAIL() << "an evaluation file was labelled";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "map files");
  }
  EXPECT_FALSE(fs::exists(tmp_ / "x"));
  p = dungeonLaser();
  p.maps = 3;
  EXPECT_THROW(generateDataset(p, tmp_ / "x"), ParameterError);
}

TEST_F(DatasetFiles, RollsOutExploreLiteButNoLookaheadBase) {
  DatasetParams p = dungeonLaser();
  p.files.resize(1);
  p.maps = 1;
  p.rollout_base = defaultPlannerConfig("explore-lite");
  EXPECT_GT(generateDataset(p, tmp_ / "explore-lite").samples, 10U);
  const auto card = nlohmann::json::parse(bytes(tmp_ / "explore-lite" / "card.json"));
  EXPECT_TRUE(card.at("rollout").contains("explore_lite"));
  p.rollout_base = defaultPlannerConfig("bound");
  EXPECT_THROW(generateDataset(p, tmp_ / "bound"), ParameterError);
}

TEST_F(DatasetFiles, FutureReturnLabelsRefuseTheLaser) {
  DatasetParams p;
  p.oracle.sensor.shape = SensorShape::Laser;
  EXPECT_THROW(generateDataset(p, tmp_ / "x"), ParameterError);
}

// Datasets made before these options keep their card (and so resume).
TEST_F(DatasetFiles, GeneratedMapCardsKeepTheirKeys) {
  DatasetParams p;
  RandomRectanglesParams g;
  g.width = g.height = 14;
  p.generator = g;
  p.maps = 1;
  p.label = DatasetLabel::CostToGo;
  p.planner = defaultPlannerConfig("cost-utility");
  generateDataset(p, tmp_ / "old");
  const auto card = nlohmann::ordered_json::parse(bytes(tmp_ / "old" / "card.json"));
  std::vector<std::string> world;
  for (const auto& [key, value] : card.at("world").items()) world.push_back(key);
  EXPECT_EQ(world, (std::vector<std::string>{"sensor", "radius", "occlusion", "connectivity"}));
  EXPECT_FALSE(card.at("planner").contains("with_nearest"));
  EXPECT_EQ(card.at("maps").at("generator"), "rectangles");
  EXPECT_FALSE(card.at("maps").contains("files"));
}

}  // namespace
}  // namespace scout::learn

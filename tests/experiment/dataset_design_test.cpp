// Dataset designs: one TOML file, one cost-to-go dataset per row.
#include "scout/experiment/dataset_design.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "scout/core/data_split.hpp"
#include "scout/core/error.hpp"
#include "scout/rollout/rollout.hpp"
#include "support/temp_dir.hpp"

namespace scout::experiment {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(SCOUT_DATA_DIR);

// Line numbers matter below: the first line of the text is line 1.
const char* kGood = R"(name = "tiny"
planner = "cost-utility"
alpha = 1
beta = 15
with_nearest = true
rollout_base = "nearest"

[[rows]]
name = "rooms-30"
generator = "rooms"
size = 30
count = 3
base_seed = 93999801
sensor = "circle"
radius = 5
occlusion = true
connectivity = 8

[[rows]]
name = "dungeon"
folder = "dungeon/train"
split = "dev"
count = 2
image_rule = "dungeon"
downsample = 8
base_seed = 93999802
sensor = "laser"
range = 12
fov = 180
beams = 90
done_unexplored = 4
rollout_base = "explore-lite"
every = 3
)";

TEST(DatasetDesign, ReadsEveryRowWithTheTopLevelDefaults) {
  const DatasetDesign d = parseDatasetDesign(kGood, "tiny.toml", kData);
  EXPECT_EQ(d.name, "tiny");
  ASSERT_EQ(d.rows.size(), 2U);
  const learn::DatasetParams& rooms = d.rows[0].params;
  EXPECT_EQ(d.rows[0].name, "rooms-30");
  EXPECT_EQ(rooms.label, learn::DatasetLabel::CostToGo);
  ASSERT_TRUE(std::holds_alternative<RoomsParams>(rooms.generator));
  EXPECT_EQ(std::get<RoomsParams>(rooms.generator).width, 30);
  EXPECT_EQ(rooms.maps, 3);
  EXPECT_EQ(rooms.base_seed, 93999801U);
  EXPECT_EQ(rooms.oracle.sensor.shape, SensorShape::Circle);
  EXPECT_EQ(rooms.oracle.sensor.radius, 5);
  EXPECT_TRUE(rooms.oracle.sensor.occlusion);
  EXPECT_EQ(rooms.oracle.connectivity, Connectivity::Eight);
  EXPECT_EQ(rooms.done_unexplored, 0);
  EXPECT_EQ(rooms.planner.name, "cost-utility");
  EXPECT_EQ(rooms.planner.frontier.evaluator.weights.beta, 15);
  EXPECT_TRUE(rooms.planner.frontier.sampling.with_nearest);
  EXPECT_EQ(rooms.rollout_base.name, "nearest");
  EXPECT_EQ(rooms.every, 2);

  const learn::DatasetParams& dungeon = d.rows[1].params;
  ASSERT_EQ(dungeon.files.size(), 2U);
  EXPECT_EQ(dungeon.maps, 2);
  for (const fs::path& f : dungeon.files) {
    EXPECT_EQ(fileSplitOf(f.filename().string()), FileSplit::Development) << f;
  }
  EXPECT_EQ(dungeon.read.image_rule, io::ImageRule::Dungeon);
  EXPECT_EQ(dungeon.read.downsample, 8);
  EXPECT_EQ(dungeon.oracle.sensor.shape, SensorShape::Laser);
  EXPECT_EQ(dungeon.oracle.sensor.laser.fov, 180);
  EXPECT_EQ(dungeon.oracle.sensor.laser.beams, 90);
  EXPECT_EQ(dungeon.done_unexplored, 4);
  EXPECT_EQ(dungeon.rollout_base.name, "explore-lite");
  EXPECT_EQ(dungeon.every, 3);
  EXPECT_TRUE(dungeon.planner.frontier.sampling.with_nearest);

  const DatasetDesign quick = quickDesign(d);
  for (const DatasetDesignRow& row : quick.rows) EXPECT_EQ(row.params.maps, 1);
  EXPECT_EQ(quick.rows[1].params.files.size(), 1U);
}

// The message is "FILE:LINE: KEY: ...".
std::string parseError(const std::string& text, const BaseSeedCheck& check = {}) {
  try {
    parseDatasetDesign(text, "d.toml", kData, check);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(DatasetDesign, AnUnknownKeyIsNamedWithItsLine) {
  const std::string e = parseError(replaced(kGood, "radius = 5", "raduis = 5"));
  EXPECT_NE(e.find("d.toml:15: unknown key rows[0].raduis"), std::string::npos) << e;
  const std::string top = parseError(replaced(kGood, "beta = 15", "betta = 15"));
  EXPECT_NE(top.find("d.toml:4: unknown key betta"), std::string::npos) << top;
  const std::string type = parseError(replaced(kGood, "count = 3", "count = \"3\""));
  EXPECT_NE(type.find("d.toml:12: rows[0].count: expected an integer"), std::string::npos) << type;
  const std::string replan =
      parseError(replaced(kGood, "connectivity = 8", "replan = \"receding\""));
  EXPECT_NE(replan.find("d.toml:17: rows[0].replan: not a key of a design row"), std::string::npos)
      << replan;
}

TEST(DatasetDesign, RefusesEvaluationFilesAndSeeds) {
  const std::string split = parseError(replaced(kGood, "split = \"dev\"", "split = \"eval\""));
  EXPECT_NE(split.find("d.toml:22: rows[1].split: expected \"train\" or \"dev\""),
            std::string::npos)
      << split;
  // "all" holds evaluation files of the folder.
  const std::string all = parseError(
      replaced(replaced(kGood, "split = \"dev\"", "split = \"all\""), "count = 2", "count = 40"));
  EXPECT_NE(all.find("d.toml:22: rows[1].split: holds"), std::string::npos) << all;
  const BaseSeedCheck refuse = [](std::uint64_t seed) {
    if (seed == 93999802) throw ParameterError("base_seed", std::to_string(seed), "another");
  };
  const std::string seed = parseError(kGood, refuse);
  EXPECT_NE(seed.find("d.toml:26: rows[1].base_seed:"), std::string::npos) << seed;
  const std::string twice = parseError(replaced(kGood, "93999802", "93999801"));
  EXPECT_NE(twice.find("d.toml:26: rows[1].base_seed: the base seed 93999801 is used by another"),
            std::string::npos)
      << twice;
}

TEST(DatasetDesign, RefusesALookaheadBaseAndTwoSizes) {
  const std::string base =
      parseError(replaced(kGood, "rollout_base = \"nearest\"", "rollout_base = \"bound\""));
  EXPECT_NE(base.find("d.toml:6: rollout_base: expected a classic planner"), std::string::npos)
      << base;
  const std::string sizes = parseError(replaced(kGood, "size = 30", "sizes = [30, 40]"));
  EXPECT_NE(sizes.find("d.toml:11: rows[0].sizes: expected one size"), std::string::npos) << sizes;
}

// Horizon-cut rows may extrapolate at the decision's rate (rollout.hpp); a
// DAgger round collects with the learned planner and its model.
TEST(DatasetDesign, ReadsTheRolloutTerminalAndALearnedCollector) {
  const DatasetDesign own = parseDatasetDesign(kGood, "tiny.toml", kData);
  EXPECT_EQ(own.rows[0].params.rollout_terminal, RolloutTerminal::OwnRate);
  const DatasetDesign rate = parseDatasetDesign(
      replaced(kGood, "every = 3", "every = 3\nrollout_terminal = \"decision-rate\""), "t.toml",
      kData);
  EXPECT_EQ(rate.rows[0].params.rollout_terminal, RolloutTerminal::OwnRate);
  EXPECT_EQ(rate.rows[1].params.rollout_terminal, RolloutTerminal::DecisionRate);
  const std::string bad =
      parseError(replaced(kGood, "every = 3", "every = 3\nrollout_terminal = \"own\""));
  EXPECT_NE(bad.find("d.toml:34: rows[1].rollout_terminal:"), std::string::npos) << bad;
  EXPECT_NE(bad.find("own-rate or decision-rate"), std::string::npos) << bad;

  const std::string learned = replaced(kGood, "planner = \"cost-utility\"\nalpha = 1\nbeta = 15",
                                       "planner = \"learned\"\nmodel = \"m.json\"\nN = 30");
  const DatasetDesign dagger = parseDatasetDesign(learned, "t.toml", kData);
  for (const DatasetDesignRow& row : dagger.rows) {
    EXPECT_EQ(row.params.planner.name, "learned");
    EXPECT_EQ(row.params.planner_model, kData / "m.json");
    EXPECT_EQ(row.params.planner.frontier.sampling.n, 30);
  }
  const std::string no_model = parseError(replaced(learned, "model = \"m.json\"\n", ""));
  EXPECT_NE(no_model.find("give its file as model"), std::string::npos) << no_model;
  const std::string stray = parseError(replaced(kGood, "alpha = 1", "model = \"m.json\""));
  EXPECT_NE(stray.find("is for a planner that takes a cost-to-go model"), std::string::npos)
      << stray;
}

TEST(DatasetDesign, GeneratesEveryRowAndResumes) {
  const scout::testing::TempDir tmp("dataset-design");
  DatasetDesign d = quickDesign(parseDatasetDesign(kGood, "tiny.toml", kData));
  const auto rows = generateDesign(d, tmp / "out", 2);
  ASSERT_EQ(rows.size(), 2U);
  for (const DesignRowSummary& row : rows) {
    EXPECT_GT(row.summary.samples, 0U) << row.name;
    EXPECT_TRUE(fs::exists(tmp / "out" / row.name / "card.json")) << row.name;
  }
  EXPECT_TRUE(fs::exists(tmp / "out" / "design.toml"));
  for (const DesignRowSummary& row : generateDesign(d, tmp / "out", 1)) {
    EXPECT_TRUE(row.summary.already_complete) << row.name;
  }
}

TEST(DatasetDesign, TheShippedDesignReadsAndStaysOnTrainingFiles) {
  const DatasetDesign d =
      loadDatasetDesign(fs::path(SCOUT_SOURCE_DIR) / "configs/generalize_train.toml");
  ASSERT_GE(d.rows.size(), 10U);
  std::set<fs::path> files;  // each file in one row only
  for (const DatasetDesignRow& row : d.rows) {
    for (const fs::path& f : row.params.files) {
      EXPECT_EQ(fileSplitOf(f.filename().string()), FileSplit::Training) << row.name << " " << f;
      EXPECT_TRUE(files.insert(f).second) << row.name << " " << f;
    }
    EXPECT_GE(row.params.base_seed, 93000001U) << row.name;
    EXPECT_LT(row.params.base_seed, 93001000U) << row.name;
  }
}

}  // namespace
}  // namespace scout::experiment

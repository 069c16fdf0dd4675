#include "studies/generalize/generalize.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "experiment/experiment_test_support.hpp"
#include "scout/core/error.hpp"
#include "scout/experiment/learn_model_files.hpp"

namespace scout::experiment {
namespace {

using testing::TempFolder;

constexpr const char* kDesign = R"(name = "g"
episodes = 1
[[map_sets]]
name = "rect"
generator = "rectangles"
size = 20
count = 5
base_seed = 0
development = { base_seed = 111, count = 3 }
evaluation = { base_seed = 222 }
quick = { count = 1 }
[[map_sets]]
name = "rooms"
generator = "rooms"
size = 24
count = 4
base_seed = 0
development = { skip = true }
evaluation = { base_seed = 333 }
[[worlds]]
name = "square"
sensor = "square"
radius = 2
map_sets = ["rect", "rooms"]
best_classic = { rect = "near" }
[[worlds]]
name = "laser"
sensor = "laser"
range = 6
start = "per-episode"
episodes = 2
map_sets = ["rooms"]
[[planners]]
name = "near"
planner = "nearest"
classic = true
[[planners]]
name = "cu"
planner = "cost-utility"
classic = true
[[planners]]
name = "bound"
planner = "bound"
base = "nearest"
map_sets = ["rect"]
)";

std::filesystem::path write(const TempFolder& dir, const std::string& text) {
  const auto path = dir / "design.toml";
  std::ofstream(path) << text;
  return path;
}

TEST(Generalize, EvaluationWorldsTakeTheirSetsKeysAndPlanners) {
  TempFolder dir;
  const auto worlds = generalizeWorlds(write(dir, kDesign), GeneralizeDesign{});
  ASSERT_EQ(worlds.size(), 2u);
  const GeneralizeWorld& square = worlds[0];
  EXPECT_EQ(square.name, "square");
  EXPECT_EQ(square.config.name, "g / square");
  EXPECT_EQ(square.config.world.sensor.radius, 2);
  ASSERT_EQ(square.config.map_sets.size(), 2u);
  EXPECT_EQ(square.config.map_sets[0].base_seed, 222u);
  EXPECT_EQ(square.config.map_sets[0].count, 5);
  EXPECT_EQ(square.config.map_sets[1].base_seed, 333u);
  EXPECT_EQ(square.classic, (std::vector<std::string>{"near", "cu"}));
  EXPECT_EQ(square.best_classic.at("rect"), "near");
  ASSERT_EQ(square.config.planners.size(), 3u);
  EXPECT_EQ(square.config.planners[2].map_sets, (std::vector<std::string>{"rect"}));
  // The laser world has no rect: the bound, limited to rect, sits it out.
  const GeneralizeWorld& laser = worlds[1];
  EXPECT_EQ(laser.config.world.sensor.shape, SensorShape::Laser);
  EXPECT_EQ(laser.config.world.start, StartPolicy::PerEpisode);
  EXPECT_EQ(laser.config.episodes, 2);
  ASSERT_EQ(laser.config.planners.size(), 2u);
  EXPECT_TRUE(laser.best_classic.empty());
}

TEST(Generalize, DevelopmentAndQuickModesOverlayTheirKeys) {
  TempFolder dir;
  GeneralizeDesign design;
  design.development = true;
  const auto dev = generalizeWorlds(write(dir, kDesign), design);
  // rooms is evaluation only: the laser world has nothing left and is left out.
  ASSERT_EQ(dev.size(), 1u);
  ASSERT_EQ(dev[0].config.map_sets.size(), 1u);
  EXPECT_EQ(dev[0].config.map_sets[0].base_seed, 111u);
  EXPECT_EQ(dev[0].config.map_sets[0].count, 3);
  design.quick = true;
  EXPECT_EQ(generalizeWorlds(write(dir, kDesign), design)[0].config.map_sets[0].count, 1);
}

TEST(Generalize, BadDesignsNameTheFileLineAndKey) {
  TempFolder dir;
  const auto errorOf = [&](const std::string& text) {
    try {
      generalizeWorlds(write(dir, text), GeneralizeDesign{});
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  std::string unknown_set = kDesign;
  unknown_set.replace(unknown_set.find(R"(map_sets = ["rooms"])"), 20, R"(map_sets = ["roomz"])");
  const std::string e1 = errorOf(unknown_set);
  EXPECT_NE(e1.find("design.toml:"), std::string::npos) << e1;
  EXPECT_NE(e1.find("worlds[1].map_sets: no map set named \"roomz\""), std::string::npos) << e1;
  std::string not_classic = kDesign;
  not_classic.replace(not_classic.find(R"(rect = "near")"), 13, R"(rect = "bound")");
  EXPECT_NE(errorOf(not_classic).find("is not a planner marked classic = true"), std::string::npos);
  EXPECT_NE(errorOf("name = \"x\"\n").find("missing [[worlds]]"), std::string::npos);
}

TEST(Generalize, TheBestClassicIsTheLowestMuWithoutFailures) {
  Report report;
  const auto row = [](const std::string& planner, double mu, std::size_t failed) {
    GroupStats g;
    g.map_set = "s";
    g.planner = planner;
    g.mu = mu;
    g.maps = 3;
    g.planned = g.episodes = 3;
    g.failed = failed;
    return g;
  };
  report.rows = {row("a", 120, 0), row("b", 100, 1), row("c", 110, 0), row("learned", 90, 0)};
  EXPECT_EQ(bestClassic(report, "s", {"a", "b", "c"}), "c");  // b failed once
  EXPECT_EQ(bestClassic(report, "s", {"b"}), "");
  EXPECT_EQ(bestClassic(report, "other", {"a", "c"}), "");
}

TEST(Generalize, TheShippedDesignExpandsInBothModes) {
  const std::filesystem::path design =
      std::filesystem::path(SCOUT_SOURCE_DIR) / "configs/generalize.toml";
  GeneralizeDesign dev;
  dev.development = true;
  const auto development = generalizeWorlds(design, dev, learnModelFiles());
  const auto evaluation = generalizeWorlds(design, GeneralizeDesign{}, learnModelFiles());
  EXPECT_EQ(evaluation.size(), development.size() + 1);  // the HouseExpo plans: evaluation only
  // No map seed and no DungeonMaps file is shared by the two modes.
  for (std::size_t w = 0; w < development.size(); ++w) {
    ASSERT_EQ(development[w].name, evaluation[w].name);
    for (std::size_t s = 0; s < development[w].config.map_sets.size(); ++s) {
      const MapSetSpec& d = development[w].config.map_sets[s];
      const MapSetSpec& e = evaluation[w].config.map_sets[s];
      EXPECT_NE(d.base_seed, e.base_seed) << d.name;
      for (const auto& file : d.files) {
        EXPECT_EQ(std::find(e.files.begin(), e.files.end(), file), e.files.end()) << file;
      }
    }
  }
}

}  // namespace
}  // namespace scout::experiment

#include "studies/paper/beyond.hpp"

#include <gtest/gtest.h>

#include "scout/core/error.hpp"

namespace scout::paper {
namespace {

using namespace experiment;

TEST(BeyondConfig, QuickKeepsEveryFamilyAndSideWithOneMap) {
  const ExperimentConfig full = beyondConfig(defaultBeyondConfig(), {});
  const ExperimentConfig quick = beyondConfig(defaultBeyondConfig(), {true, false});
  ASSERT_EQ(quick.map_sets.size(), full.map_sets.size());
  for (std::size_t i = 0; i < quick.map_sets.size(); ++i) {
    EXPECT_EQ(quick.map_sets[i].sizes, full.map_sets[i].sizes);
    EXPECT_EQ(quick.map_sets[i].count, 1);
    EXPECT_EQ(quick.episodesFor(quick.map_sets[i]), 1);
  }
  EXPECT_EQ(full.episodesFor(full.map_sets[0]), 10);
  EXPECT_EQ(full.map_sets[0].count, 20);
  for (const PlannerSpec& p : quick.planners) {
    if (p.config.isLookahead()) {
      EXPECT_EQ(p.config.lookahead.horizon, 30) << p.label;
    }
  }
}

TEST(BeyondConfig, BoundOnlyRunsTheBaselineAndTheBoundOnRandomMaps) {
  const ExperimentConfig c = beyondConfig(defaultBeyondConfig(), {false, true});
  for (const MapSetSpec& s : c.map_sets) EXPECT_EQ(s.name.rfind("rect-la-", 0), 0U) << s.name;
  ASSERT_GE(c.planners.size(), 2U);
  for (const PlannerSpec& p : c.planners) {
    EXPECT_TRUE(p.label == "cu-1:15" || p.config.name == "bound") << p.label;
  }
}

GroupStats row(const std::string& set, int side, const std::string& planner, double mu, double s) {
  GroupStats g;
  g.map_set = set;
  g.map_group = std::to_string(side) + "x" + std::to_string(side);
  g.planner = planner;
  g.episodes = 10;
  g.maps = 5;
  g.mu = mu;
  if (planner != "cu-1:15") {
    g.baseline = "cu-1:15";
    g.pairs = 5;
    g.improvement.s = s;
    g.improvement.lo = s - 1;
    g.improvement.hi = s + 1;
    g.wilcoxon.p = 0.0625;
  }
  return g;
}

TEST(BeyondTables, PrintEveryPlannerWhereItRanAndRefuseMissingRows) {
  ExperimentConfig c = beyondConfig(defaultBeyondConfig(), {true, false});
  c.map_sets.resize(2);  // rect and rect-la-50
  c.map_sets[0].sizes = {{50, 50}};
  Report r;
  r.rows = {row("rect", 50, "cu-1:15", 700, 0), row("rect", 50, "learned", 690, 1.43),
            row("rect", 50, "paper-1:12:1:20", 710, -1.25),
            row("rect-la-50", 50, "cu-1:15", 705, 0), row("rect-la-50", 50, "bound", 560, 20.5)};
  Report nearest;
  nearest.rows = {row("rect", 50, "learned", 690, -2.5)};
  nearest.rows[0].baseline = "nearest";
  const std::string table = beyondTables(r, nearest, c);
  EXPECT_NE(table.find("| 50 | 700.0 | +20.50 [+19.50, +21.50], p 0.062 (5) | - | "
                       "+1.43 [+0.43, +2.43], p 0.062 (5) | -1.25 [-2.25, -0.25], p 0.062 (5) "
                       "| +6.5 | -2.50 [-3.50, -1.50], p 0.062 (5) |"),
            std::string::npos)
      << table;
  r.rows.erase(r.rows.begin() + 1);  // no learned row
  EXPECT_THROW(beyondTables(r, nearest, c), Error);
}

TEST(RoomsConfirmation, TheDesignIsFourHundredRoomsMapsOfOneFiftyAndQuickKeepsOne) {
  const ExperimentConfig full = roomsConfirmationConfig(defaultRoomsConfirmationConfig(), {});
  ASSERT_EQ(full.map_sets.size(), 1U);
  EXPECT_EQ(full.map_sets[0].base_seed, kBeyondConfirmationSeed);
  EXPECT_EQ(full.map_sets[0].count, 400);
  EXPECT_EQ(full.episodesFor(full.map_sets[0]), 1);
  ASSERT_EQ(full.map_sets[0].sizes.size(), 1U);
  EXPECT_EQ(full.map_sets[0].sizes[0].width, 150);
  EXPECT_GE(full.plannerIndex("learned"), 0);
  EXPECT_GE(full.plannerIndex("nearest"), 0);
  const ExperimentConfig quick =
      roomsConfirmationConfig(defaultRoomsConfirmationConfig(), {true, false});
  EXPECT_EQ(quick.map_sets[0].count, 1);
  EXPECT_EQ(quick.map_sets[0].sizes, full.map_sets[0].sizes);
  EXPECT_THROW(roomsConfirmationConfig(defaultRoomsConfirmationConfig(), {false, true}),
               ParameterError);
}

TEST(RoomsConfirmation, TablePrintsBothComparisonsAndRefusesMissingRows) {
  ExperimentConfig c = roomsConfirmationConfig(defaultRoomsConfirmationConfig(), {true, false});
  Report r;
  r.rows = {row("rooms", 150, "cu-1:15", 9300, 0), row("rooms", 150, "nearest", 7980, 14.2),
            row("rooms", 150, "learned", 7840, 15.7)};
  Report nearest;
  nearest.rows = {row("rooms", 150, "learned", 7840, 1.7),
                  row("rooms", 150, "cu-1:15", 9300, -16.6)};
  // row() leaves cu-1:15 without a comparison (its own baseline); here it has one.
  nearest.rows[1] = row("rooms", 150, "learned", 9300, -16.6);
  nearest.rows[1].planner = "cu-1:15";
  for (GroupStats& g : nearest.rows) g.baseline = "nearest";
  const std::string table = roomsConfirmationTable(r, nearest, c);
  EXPECT_NE(table.find("| rooms | 150 | learned | 5 | 7840.0 | +15.70 [+14.70, +16.70], p 0.062 "
                       "(5) | +1.70 [+0.70, +2.70], p 0.062 (5) |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("| rooms | 150 | nearest | 5 | 7980.0 | +14.20 [+13.20, +15.20], p 0.062 "
                       "(5) | (baseline) |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("| rooms | 150 | cu-1:15 | 5 | 9300.0 | (baseline) | -16.60 [-17.60, "
                       "-15.60], p 0.062 (5) |"),
            std::string::npos)
      << table;
  r.rows.pop_back();  // no learned row
  EXPECT_THROW(roomsConfirmationTable(r, nearest, c), Error);
}

}  // namespace
}  // namespace scout::paper

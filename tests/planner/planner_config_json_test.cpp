// The one serializer of planner parameters: its keys, their order and the
// keys left out (so job params made before an option stay the same).
#include "scout/planner/planner_config_json.hpp"

#include <gtest/gtest.h>

namespace scout {
namespace {

TEST(PlannerConfigJson, DefaultPaperPlanner) {
  EXPECT_EQ(plannerConfigJson(defaultPlannerConfig("paper")).dump(),
            R"({"name":"paper","alpha":1.0,"beta":12.0,"gamma":0.0,"delta":20.0,"N":15,"k":12,)"
            R"("filter_mask":"current","filter_sizes":[5,7,9],"filter_thresholds":[24,47,78],)"
            R"("reference":false})");
}

TEST(PlannerConfigJson, NearestHasOnlyItsName) {
  EXPECT_EQ(plannerConfigJson(defaultPlannerConfig("nearest")).dump(), R"({"name":"nearest"})");
}

TEST(PlannerConfigJson, OtherReadingsAndLookahead) {
  PlannerConfig c = defaultPlannerConfig("rollout");
  c.frontier.evaluator.filters.combine = PocketFilterCombine::Count;
  c.frontier.evaluator.filters.compare = PocketFilterCompare::Above;
  c.lookahead.seeds = 3;
  c.lookahead.threads = 4;  // not a parameter of the results
  const nlohmann::ordered_json j = plannerConfigJson(c);
  EXPECT_EQ(j["filter_combine"], "count");
  EXPECT_EQ(j["filter_compare"], "gt");
  EXPECT_FALSE(j.contains("filter_set"));
  EXPECT_FALSE(j.contains("filter_counts"));
  EXPECT_EQ(j["lookahead"].dump(),
            R"({"base":"cost-utility","horizon":0,"seeds":3,"samples":4,"prior":"rectangles",)"
            R"("budget_ms":0.0})");
  c.name = "bound";
  EXPECT_EQ(plannerConfigJson(c)["lookahead"].dump(),
            R"({"base":"cost-utility","horizon":0,"seeds":3})");
}

}  // namespace
}  // namespace scout

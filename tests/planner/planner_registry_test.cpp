// The planner registry: its one table of names, kinds and defaults, and the
// rule for a planner that is given a model.
#include "scout/planner/planner_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "scout/core/error.hpp"

namespace scout {
namespace {

TEST(PlannerRegistry, NamesAndKindsComeFromOneTable) {
  EXPECT_EQ(plannerNames(),
            (std::vector<std::string>{"paper", "cost-utility", "max-gain", "cost-utility-footprint",
                                      "nearest", "explore-lite", "bound", "rollout", "learned"}));
  EXPECT_EQ(classicPlannerNames(),
            (std::vector<std::string>{"paper", "cost-utility", "max-gain", "cost-utility-footprint",
                                      "nearest", "explore-lite"}));
  for (const std::string& name : plannerNames()) {
    const PlannerConfig c = defaultPlannerConfig(name);
    EXPECT_EQ(c.name, name);
    EXPECT_EQ(c.isLookahead(), plannerKind(name) == PlannerKind::Lookahead) << name;
    EXPECT_NO_THROW(c.validate()) << name;
  }
  EXPECT_EQ(plannerKind("learned"), PlannerKind::Learned);
  EXPECT_EQ(plannerKind("bound"), PlannerKind::Lookahead);
  EXPECT_THROW(plannerKind("greedy"), ParameterError);
  EXPECT_THROW(defaultPlannerConfig("greedy"), ParameterError);
}

TEST(PlannerRegistry, FootprintCostUtilityScalesBetaByTheFootprintsCells) {
  EXPECT_DOUBLE_EQ(footprintBetaScale(SensorModel{}), 1.0);  // the paper's 7 x 7
  EXPECT_DOUBLE_EQ(footprintBetaScale(SensorModel(SensorShape::Square, 1)), 9.0 / 49);
  SensorModel laser(SensorShape::Laser, 1);
  laser.laser.range = 20;
  EXPECT_NEAR(footprintBetaScale(laser), 3.14159265 * 400 / 49, 1e-6);  // the disc
  laser.laser.fov = 90;
  EXPECT_NEAR(footprintBetaScale(laser), 3.14159265 * 100 / 49, 1e-6);
  // At the paper's sensor it decides as cost-utility 1:15 does.
  const OccupancyGrid truth(20, 20, CellState::Free);
  Belief belief(20, 20);
  belief.scan(truth, Cell{3, 3}, Footprint(SensorModel{}));
  Rng a(4);
  Rng b(4);
  const auto cu = makePlanner(defaultPlannerConfig("cost-utility"), SensorModel{});
  const auto fp = makePlanner(defaultPlannerConfig("cost-utility-footprint"), SensorModel{});
  const Decision x = cu->decide(PlanningContext{belief, Cell{3, 3}, a});
  const Decision y = fp->decide(PlanningContext{belief, Cell{3, 3}, b});
  ASSERT_GE(x.chosen, 0);
  EXPECT_EQ(x.best()->point, y.best()->point);
  EXPECT_EQ(x.best()->score, y.best()->score);
}

TEST(PlannerRegistry, DefaultWeights) {
  const auto weights = [](const std::string& name, bool with_model) {
    const HeuristicWeights w = defaultPlannerConfig(name, with_model).frontier.evaluator.weights;
    return std::vector<double>{w.alpha, w.beta, w.gamma, w.delta};
  };
  EXPECT_EQ(weights("paper", false), (std::vector<double>{1, 12, 0, 20}));
  EXPECT_EQ(weights("cost-utility", false), (std::vector<double>{1, 15, 0, 0}));
  EXPECT_EQ(weights("max-gain", false), (std::vector<double>{1, 0, 0, 0}));
  EXPECT_EQ(weights("bound", false), (std::vector<double>{1, 15, 0, 0}));
  EXPECT_EQ(weights("learned", false), (std::vector<double>{0, 0, 1, 0}));
  // The paper's planner with a model means gamma = 1; the classic planners
  // keep gamma = 0 (a model loaded for a comparison does not change them).
  EXPECT_EQ(weights("paper", true), (std::vector<double>{1, 12, 1, 20}));
  EXPECT_EQ(weights("cost-utility", true), (std::vector<double>{1, 15, 0, 0}));
  EXPECT_EQ(weights("learned", true), (std::vector<double>{0, 0, 1, 0}));
  EXPECT_TRUE(defaultPlannerConfig("paper", true).needsModel());
  EXPECT_FALSE(defaultPlannerConfig("paper").needsModel());
  EXPECT_TRUE(defaultPlannerConfig("learned").needsModel());
  EXPECT_FALSE(defaultPlannerConfig("nearest", true).needsModel());
}

}  // namespace
}  // namespace scout

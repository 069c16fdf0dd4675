// The planner registry: its one table of names, kinds and defaults, and the
// rule for a planner that is given a model.
#include "scout/planner/planner_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "scout/core/error.hpp"
#include "scout/rollout/planner_factory.hpp"

namespace scout {
namespace {

TEST(PlannerRegistry, NamesKindsAndTraitsComeFromOneTable) {
  std::vector<std::string> names;
  std::vector<std::string> classic;
  for (const PlannerTraits& t : plannerTable()) {
    SCOPED_TRACE(t.name);
    EXPECT_EQ(std::count(names.begin(), names.end(), t.name), 0) << "a name twice";
    names.emplace_back(t.name);
    if (t.kind == PlannerKind::Classic) classic.emplace_back(t.name);
    EXPECT_EQ(&plannerTraits(t.name), &t);
    EXPECT_EQ(plannerKind(t.name), t.kind);
    EXPECT_GT(std::string(t.summary).size(), 10u);
    EXPECT_GT(std::string(t.source).size(), 5u);
    const PlannerConfig c = defaultPlannerConfig(t.name);
    EXPECT_EQ(c.name, t.name);
    EXPECT_EQ(&c.traits(), &t);
    EXPECT_EQ(c.isLookahead(), t.kind == PlannerKind::Lookahead);
    EXPECT_EQ(c.usesFrontierParams(), t.params == PlannerParamBlock::Frontier);
    EXPECT_EQ(c.takesModel(), t.model != PlannerModel::None);
    EXPECT_EQ(c.needsModel(), t.model == PlannerModel::CostToGo);
    EXPECT_NO_THROW(c.validate());
    // A required model has a shipped default; only look-ahead planners read the
    // true map or draw prior maps; the frontier parameters come with a model slot.
    if (t.model == PlannerModel::CostToGo) {
      EXPECT_NE(t.shipped_model, nullptr);
    }
    if (t.needs_truth || t.samples_prior_maps) {
      EXPECT_EQ(t.kind, PlannerKind::Lookahead);
    }
    EXPECT_EQ(t.params == PlannerParamBlock::Frontier, t.model != PlannerModel::None);
    // The planner layer's own planners come with a factory; rollout/ registers
    // the others when the first planner is built.
    if (t.kind != PlannerKind::Lookahead) {
      EXPECT_NE(t.factory, nullptr);
    }
  }
  EXPECT_EQ(plannerNames(), names);
  EXPECT_EQ(classicPlannerNames(), classic);
  (void)makePlanner(defaultPlannerConfig(names.front()), SensorModel{});
  for (const PlannerTraits& t : plannerTable()) EXPECT_NE(t.factory, nullptr) << t.name;
  EXPECT_THROW(plannerKind("greedy"), ParameterError);
  EXPECT_THROW(plannerTraits("greedy"), ParameterError);
  EXPECT_THROW(defaultPlannerConfig("greedy"), ParameterError);
  EXPECT_THROW(registerPlannerFactory("greedy", nullptr), ParameterError);
}

TEST(PlannerRegistry, ALookaheadPlannerReadsItsBasePolicysTraits) {
  for (const PlannerTraits& t : plannerTable()) {
    if (t.kind != PlannerKind::Lookahead) continue;
    for (const std::string& base : classicPlannerNames()) {
      PlannerConfig c = defaultPlannerConfig(t.name);
      c.lookahead.base = base;
      const PlannerTraits& b = plannerTraits(base);
      EXPECT_EQ(c.singleCandidate(), b.single_candidate) << t.name << " over " << base;
      EXPECT_EQ(c.usesExploreLiteParams(), b.params == PlannerParamBlock::ExploreLite)
          << t.name << " over " << base;
    }
  }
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

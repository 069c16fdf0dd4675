#pragma once
/// Yamauchi (1997): go to the nearest frontier cell by path length on the
/// belief (unknown as free). Ties go to the cell nearer in Euclidean distance,
/// then the earlier in row-major order.

#include "scout/planner/planner.hpp"
#include "scout/search/multi_goal.hpp"

namespace scout {

class NearestFrontierPlanner final : public Planner {
 public:
  explicit NearestFrontierPlanner(Connectivity connectivity);
  [[nodiscard]] std::string name() const override { return "nearest"; }
  using Planner::decide;
  void decide(const PlanningContext& context, Decision& out) override;

 private:
  search::MultiGoalSearch search_;
  search::PassabilityGrid passable_;
};

}  // namespace scout

#pragma once
/// Yamauchi (1997): go to the nearest frontier cell by path length on the
/// belief (unknown as free). Ties go to the cell nearer in Euclidean distance,
/// then the earlier in row-major order.
///
/// A decision costs what changed plus a search to the nearest frontier layer:
/// the frontier (FrontierTracker) and the passability grid follow the belief's
/// explored log, and NearestGoalSearch stops once the nearest frontier cells are
/// settled, since no farther cell can win. The reference path (today's
/// definition: a full frontier scan, a rebuilt passability grid and a search to
/// every frontier cell) makes the same decisions; tests compare the two.

#include <cstddef>
#include <cstdint>

#include "scout/frontier/frontier_tracker.hpp"
#include "scout/heuristic/belief_passability.hpp"
#include "scout/planner/planner.hpp"
#include "scout/search/multi_goal.hpp"
#include "scout/search/nearest_goal.hpp"

namespace scout {

class NearestFrontierPlanner final : public Planner {
 public:
  /// `reference`: decide by the plain definition (slow; for checks).
  explicit NearestFrontierPlanner(Connectivity connectivity, bool reference = false);
  [[nodiscard]] std::string name() const override { return "nearest"; }
  using Planner::decide;
  /// Decision::frontier holds every frontier cell, in an order that depends on
  /// the path taken (the reference's: by Euclidean distance to the agent).
  void decide(const PlanningContext& context, Decision& out) override;

 private:
  void decideReference(const PlanningContext& context, Decision& decision);

  bool reference_;
  search::MultiGoalSearch search_;  // the reference path's
  search::NearestGoalSearch nearest_;
  FrontierTracker tracker_;
  BeliefPassability passable_;
  search::PassabilityGrid reference_passable_;
};

}  // namespace scout

#include "scout/planner/explore_lite.hpp"

#include "scout/core/error.hpp"
#include "scout/search/passability.hpp"

namespace scout {

void ExploreLiteParams::validate() const {
  requireInRange("potential_scale", potential_scale, 0.0, 1e6);
  requireInRange("gain_scale", gain_scale, 0.0, 1e6);
  requireInRange("min_frontier_size", min_frontier_size, 0.0, 1e6);
  requireInRange("resolution", resolution, 1e-6, 1e3);
}

bool keepsCluster(const ExploreLiteParams& params, std::size_t size) noexcept {
  return static_cast<double>(size) * params.resolution >= params.min_frontier_size;
}

double exploreLiteCost(const ExploreLiteParams& params, const FrontierCluster& cluster) noexcept {
  const double min_distance_m = cluster.min_distance * params.resolution;
  return params.potential_scale * min_distance_m * params.resolution -
         params.gain_scale * static_cast<double>(cluster.size()) * params.resolution;
}

bool exploreLiteGoal(const FrontierCluster& cluster, Cell agent, Cell& goal) noexcept {
  bool found = false;
  double best = 0;
  for (const Cell c : cluster.approach) {
    if (c == agent) continue;
    const double dx = c.x - cluster.centroid_x;
    const double dy = c.y - cluster.centroid_y;
    const double d2 = dx * dx + dy * dy;
    const bool earlier = c.y < goal.y || (c.y == goal.y && c.x < goal.x);
    if (!found || d2 < best || (d2 == best && earlier)) {
      found = true;
      best = d2;
      goal = c;
    }
  }
  return found;
}

ExploreLitePlanner::ExploreLitePlanner(const ExploreLiteParams& params, Connectivity connectivity)
    : params_(params), search_(search::SearchOptions{connectivity}) {
  params_.validate();
}

void ExploreLitePlanner::decide(const PlanningContext& context, Decision& decision) {
  decision.clear();
  decision.candidates.clear();
  costs_.clear();
  const Belief& belief = context.belief;
  clusters_search_.run(belief.map(), context.agent, clusters_);
  for (const FrontierCluster& cluster : clusters_) {
    decision.frontier.insert(decision.frontier.end(), cluster.cells.begin(), cluster.cells.end());
    if (!keepsCluster(params_, cluster.size())) continue;
    Cell goal;
    if (!exploreLiteGoal(cluster, context.agent, goal)) continue;
    decision.sampled.push_back(goal);
    costs_.push_back(exploreLiteCost(params_, cluster));
  }
  if (decision.sampled.empty()) return;
  // Every goal was reached by the flood over known free cells, so each has a
  // path; unknown counts as free, as for the other planners.
  passable_ = search::makePassability(belief.map(), search::UnknownPolicy::Free);
  decision.expansions = search_.run(passable_, context.agent, decision.sampled);
  double best_cost = 0;
  for (std::size_t i = 0; i < decision.sampled.size(); ++i) {
    const double length = search_.length(i);
    if (length < 0) continue;
    Candidate& c = decision.candidates.emplace_back();
    c.point = decision.sampled[i];
    c.reachable = true;
    c.h2 = length;
    c.score = -costs_[i];
    search_.appendPath(c.point, c.path);
    // The least cost, ties to the cluster met first.
    if (decision.chosen < 0 || costs_[i] < best_cost) {
      decision.chosen = static_cast<int>(decision.candidates.size()) - 1;
      best_cost = costs_[i];
    }
  }
}

}  // namespace scout

#include "scout/planner/frontier_planner.hpp"

#include <algorithm>

#include "scout/frontier/frontier.hpp"
#include "scout/frontier/sampling.hpp"
#include "scout/planner/nearest_frontier.hpp"

namespace scout {

void FrontierPlannerParams::validate() const {
  evaluator.validate();
  sampling.validate();
}

FrontierPlanner::FrontierPlanner(std::string name, const FrontierPlannerParams& params,
                                 const SensorModel& sensor, FutureReturnModel* h3)
    : name_(std::move(name)),
      params_(params),
      footprint_(sensor),
      h3_(h3),
      evaluator_(params.evaluator, footprint_, h3) {
  params_.validate();
  if (h3_ != nullptr) h3_->setSensor(sensor);
  if (params_.sampling.with_nearest) {
    nearest_ =
        std::make_unique<NearestFrontierPlanner>(params_.evaluator.connectivity, params_.reference);
  }
}

void FrontierPlanner::addNearestChoice(const PlanningContext& context, std::vector<Cell>& points) {
  nearest_->decide(context, nearest_decision_);
  const Candidate* choice = nearest_decision_.best();
  if (choice != nullptr && std::find(points.begin(), points.end(), choice->point) == points.end()) {
    points.push_back(choice->point);
  }
}

int FrontierPlanner::evaluate(const PlanningContext& context, std::span<const Cell> points,
                              std::vector<Candidate>& out) {
  if (params_.reference) {
    return evaluateReference(params_.evaluator, footprint_, h3_, context.belief, context.agent,
                             points, out);
  }
  if (context.best_only) return evaluator_.evaluateBest(context.belief, context.agent, points, out);
  return evaluator_.evaluate(context.belief, context.agent, points, out);
}

void FrontierPlanner::decide(const PlanningContext& context, Decision& decision) {
  decision.clear();
  const Belief& belief = context.belief;
  frontier_.clear();
  if (params_.reference) {
    sobelFrontier(belief.mask(), belief.map(), context.agent, frontier_);
  } else {
    tracker_.update(belief);
    tracker_.collect(context.agent, frontier_);
  }
  if (frontier_.empty()) {
    plainFrontier(belief.mask(), belief.map(), context.agent, frontier_);
    decision.fallback = !frontier_.empty();
  }
  if (frontier_.empty()) {
    decision.candidates.clear();
    return;
  }
  if (params_.reference) {
    sampleFrontier(frontier_, context.agent, params_.sampling, context.rng, decision.sampled);
  } else {
    // The same points without sorting the frontier; the order the reference
    // leaves it in is made only when the whole frontier is evaluated below.
    rng_before_ = context.rng;
    selectFrontierSample(frontier_, context.agent, params_.sampling, context.rng, decision.sampled);
  }
  if (nearest_) addNearestChoice(context, decision.sampled);
  decision.chosen = evaluate(context, decision.sampled, decision.candidates);
  decision.expansions = params_.reference ? 0 : evaluator_.expansions();
  if (decision.chosen < 0 && decision.sampled.size() < frontier_.size()) {
    // No sampled point is reachable: try every frontier cell before giving up,
    // in the reference's order (it decides ties).
    if (!params_.reference) {
      sampleFrontier(frontier_, context.agent, params_.sampling, *rng_before_, decision.sampled);
    }
    decision.exhaustive = true;
    decision.chosen = evaluate(context, frontier_, decision.candidates);
    decision.expansions += params_.reference ? 0 : evaluator_.expansions();
  }
  decision.frontier = frontier_;
}

}  // namespace scout

#include "scout/rollout/clairvoyant_planner.hpp"

#include <limits>

#include "scout/core/error.hpp"
#include "scout/rollout/planner_factory.hpp"

namespace scout {

PlannerConfig lookaheadBase(const PlannerConfig& config) {
  config.validate();
  PlannerConfig base = config;
  base.name = config.lookahead.base;
  return base;
}

namespace {

// The planner whose sampled, evaluated points join a one-candidate base's
// choice: Algorithm 1 with the config's frontier parameters.
PlannerConfig samplerConfig(const PlannerConfig& config) {
  PlannerConfig sampler = config;
  sampler.name = "cost-utility";
  sampler.frontier.sampling.with_nearest = false;
  return sampler;
}

}  // namespace

void ClairvoyantPlanner::joinSample(const PlanningContext& context, Decision& out) {
  sampler_->decide(context, sampled_);
  const Cell own = out.candidates[static_cast<std::size_t>(out.chosen)].point;
  for (const Candidate& c : sampled_.candidates) {
    if (c.reachable && c.point != own) out.candidates.push_back(c);
  }
  out.sampled = sampled_.sampled;
  out.sampled.push_back(own);
}

std::size_t reachableCandidates(const Decision& decision) noexcept {
  std::size_t n = 0;
  for (const Candidate& c : decision.candidates) n += c.reachable;
  return n;
}

ClairvoyantPlanner::ClairvoyantPlanner(const PlannerConfig& config, const SensorModel& sensor,
                                       const OccupancyGrid& truth, std::int64_t done_unexplored)
    : truth_(truth),
      connectivity_(config.frontier.evaluator.connectivity),
      full_rollouts_(config.lookahead.horizon == 0),
      done_unexplored_(static_cast<std::size_t>(done_unexplored)),
      base_(makePlanner(lookaheadBase(config), sensor)),
      sampler_(makePlanner(samplerConfig(config), sensor)),
      rollouts_(lookaheadBase(config), sensor, config.lookahead.horizon, config.lookahead.seeds,
                config.lookahead.threads) {}

void ClairvoyantPlanner::decide(const PlanningContext& context, Decision& out) {
  base_->decide(context, out);
  if (reachableCandidates(out) == 1) joinSample(context, out);
  if (reachableCandidates(out) < 2) return;
  if (!truth_.contains(context.agent)) {
    throw ParameterError("agent", "outside the map", "a cell of the planner's true map");
  }
  // C is the same from any cell of R; a new component means a new episode.
  if (target_.reachable.size() == 0 || !target_.reachable(context.agent)) {
    target_ = coverageTarget(truth_, context.agent, connectivity_, done_unexplored_);
  }
  const std::uint64_t seed = context.rng.bits();
  costs_.resize(out.candidates.size());
  rollouts_.evaluate(RolloutMap{truth_, target_}, context.belief, context.agent, out.candidates,
                     seed, costs_);
  if (full_rollouts_) {
    // A full-length rollout that stops short is one the base cannot finish
    // from there: its extrapolated cost is no bound, and choosing it could
    // leave the episode where the base is stuck. Finished rollouts only, or
    // the base's own choice when none finishes.
    for (RolloutCost& c : costs_) {
      if (c.cut) c.cost = std::numeric_limits<double>::infinity();
    }
  }
  const int cheapest = cheapestCandidate(out.candidates, costs_, out.chosen);
  if (cheapest >= 0) out.chosen = cheapest;
  for (std::size_t i = 0; i < out.candidates.size(); ++i) out.candidates[i].score = -costs_[i].cost;
}

}  // namespace scout

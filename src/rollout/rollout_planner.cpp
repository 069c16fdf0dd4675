#include "scout/rollout/rollout_planner.hpp"

#include <chrono>
#include <variant>

#include "scout/core/random.hpp"
#include "scout/grid/map_generator.hpp"
#include "scout/rollout/clairvoyant_planner.hpp"
#include "scout/rollout/planner_factory.hpp"

namespace scout {

namespace {
/// Salt between a hypothesised map's seed and its rollouts' seeds ("ROLL").
constexpr std::uint64_t kRolloutSalt = 0x524f4c4c;
}  // namespace

OccupancyGrid hypothesiseMap(const Belief& belief, const std::string& prior, std::uint64_t seed) {
  OccupancyGrid map(belief.width(), belief.height(), CellState::Free);
  if (prior != "free") {
    MapGeneratorParams params = defaultMapGeneratorParams(prior);
    std::visit(
        [&](auto& p) {
          p.width = belief.width();
          p.height = belief.height();
        },
        params);
    map = generateMap(params, seed);
  }
  const Mask& mask = belief.mask();
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (mask[i]) map[i] = belief.map()[i];
  }
  return map;
}

RolloutPlanner::RolloutPlanner(const PlannerConfig& config, const SensorModel& sensor)
    : params_(config.lookahead),
      connectivity_(config.frontier.evaluator.connectivity),
      base_(makePlanner(lookaheadBase(config), sensor)),
      rollouts_(lookaheadBase(config), sensor, config.lookahead.horizon, config.lookahead.seeds,
                config.lookahead.threads) {}

void RolloutPlanner::decide(const PlanningContext& context, Decision& out) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  base_->decide(context, out);
  if (reachableCandidates(out) < 2) return;
  const std::uint64_t seed = context.rng.bits();
  const std::size_t n = out.candidates.size();
  costs_.resize(n);
  sum_.assign(n, RolloutCost{});
  int used = 0;
  for (int k = 0; k < params_.samples; ++k) {
    const OccupancyGrid map = hypothesiseMap(context.belief, params_.prior,
                                             deriveSeed(seed, static_cast<std::uint64_t>(k)));
    const CoverageTarget target = coverageTarget(map, context.agent, connectivity_);
    rollouts_.evaluate(RolloutMap{map, target}, context.belief, context.agent, out.candidates,
                       deriveSeed(seed, kRolloutSalt + static_cast<std::uint64_t>(k)), costs_);
    for (std::size_t i = 0; i < n; ++i) {
      sum_[i].cost += costs_[i].cost;
      sum_[i].steps += costs_[i].steps;
      sum_[i].cut = sum_[i].cut || costs_[i].cut;
    }
    ++used;
    if (params_.budget_ms > 0 &&
        std::chrono::duration<double, std::milli>(Clock::now() - t0).count() >= params_.budget_ms) {
      break;
    }
  }
  for (RolloutCost& c : sum_) {
    c.cost /= used;
    c.steps /= used;
  }
  out.chosen = cheapestCandidate(out.candidates, sum_, out.chosen);
  for (std::size_t i = 0; i < n; ++i) out.candidates[i].score = -sum_[i].cost;
}

}  // namespace scout

#include "scout/rollout/rollout.hpp"

#include <cmath>
#include <limits>

#include "scout/core/error.hpp"
#include "scout/core/random.hpp"
#include "scout/core/worker_pool.hpp"
#include "scout/episode/episode.hpp"
#include "scout/episode/exploration.hpp"
#include "scout/rollout/planner_factory.hpp"

namespace scout {

struct RolloutEvaluator::Worker {
  std::unique_ptr<Planner> planner;
  Decision decision;
  std::uint64_t decisions = 0;
};

RolloutEvaluator::RolloutEvaluator(const PlannerConfig& base, const SensorModel& sensor,
                                   int horizon, int seeds, int threads)
    : base_(base), footprint_(sensor), horizon_(horizon), seeds_(seeds), threads_(threads) {
  requireInRange("horizon", horizon, 0, 1 << 30);
  requireInRange("rollout seeds", seeds, 1, 64);
  requireInRange("rollout threads", threads, 1, 256);
  base_.validate();
  if (base_.isLookahead() || base_.needsModel()) {
    throw ParameterError("base", base_.name, "a classic planner without a model");
  }
  for (int w = 0; w < threads; ++w) {
    auto worker = std::make_unique<Worker>();
    worker->planner = makePlanner(base_, sensor);
    workers_.push_back(std::move(worker));
  }
}

RolloutEvaluator::~RolloutEvaluator() = default;

std::uint64_t RolloutEvaluator::simulatedDecisions() const noexcept {
  std::uint64_t total = 0;
  for (const auto& w : workers_) total += w->decisions;
  return total;
}

RolloutEvaluator::Trace RolloutEvaluator::trace(const RolloutMap& world, const Belief& belief,
                                                Cell agent, std::span<const Cell> path,
                                                std::uint64_t rollout_seed, std::size_t worker) {
  Worker& w = *workers_.at(worker);
  Exploration run(world.map, world.target, footprint_, belief, agent);
  const std::size_t covered_at_start = run.covered();
  const std::int64_t cap = stepCap(horizon_, world.map.width(), world.map.height());
  Rng rng(rollout_seed);
  if (!path.empty()) run.follow(path, cap);
  while (!run.done() && run.steps() < cap) {
    w.planner->decide(PlanningContext{run.belief(), run.agent(), rng, !plain_}, w.decision);
    ++w.decisions;
    const Candidate* best = w.decision.best();
    if (best == nullptr) break;  // stuck: extrapolated like a cut rollout
    run.follow(best->path, cap);
  }
  Trace t;
  t.steps = static_cast<double>(run.steps());
  t.done = run.done();
  t.unexplored = static_cast<double>(world.target.coverable_count - run.covered());
  t.gained = static_cast<double>(run.covered() - covered_at_start);
  return t;
}

namespace {
double ownRateCost(double s, double unexplored, double gained) {
  return s + unexplored * std::max(s, 1.0) / std::max(gained, 1.0);
}
}  // namespace

double RolloutEvaluator::rolloutOnce(const RolloutMap& world, const Belief& belief, Cell agent,
                                     std::span<const Cell> path, std::uint64_t rollout_seed,
                                     std::size_t worker, std::int64_t* simulated_steps) {
  const Trace t = trace(world, belief, agent, path, rollout_seed, worker);
  if (simulated_steps != nullptr) *simulated_steps = static_cast<std::int64_t>(t.steps);
  return t.done ? t.steps : ownRateCost(t.steps, t.unexplored, t.gained);
}

void RolloutEvaluator::evaluate(const RolloutMap& world, const Belief& belief, Cell agent,
                                std::span<const Candidate> candidates, std::uint64_t seed,
                                std::span<RolloutCost> costs) {
  requireSize("rollout costs", costs.size(), candidates.size());
  const std::size_t n = candidates.size();
  const std::size_t seeds = static_cast<std::size_t>(seeds_);
  std::vector<Trace> traces(n * seeds);
  parallelFor(n * seeds, workers_.size(), [&](std::size_t worker, std::size_t t) {
    const Candidate& c = candidates[t / seeds];
    if (!c.reachable) return;
    traces[t] = trace(world, belief, agent, c.path, deriveSeed(seed, t % seeds), worker);
  });
  // The decision's rate: over its stopped rollouts, in a fixed order.
  double gained = 0, stopped_steps = 0;
  for (std::size_t t = 0; t < traces.size(); ++t) {
    if (!candidates[t / seeds].reachable || traces[t].done) continue;
    gained += traces[t].gained;
    stopped_steps += traces[t].steps;
  }
  const double rate = std::max(gained, 1.0) / std::max(stopped_steps, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    RolloutCost& out = costs[i];
    out = RolloutCost{};
    if (!candidates[i].reachable) {
      out.cost = std::numeric_limits<double>::infinity();
      continue;
    }
    for (std::size_t m = 0; m < seeds; ++m) {
      const Trace& t = traces[i * seeds + m];
      const double cost = t.done ? t.steps
                          : terminal_ == RolloutTerminal::OwnRate
                              ? ownRateCost(t.steps, t.unexplored, t.gained)
                              : t.steps + t.unexplored / rate;
      out.cost += cost;
      out.steps += t.steps;
      // A rollout is cut when it stopped before covering C.
      out.cut = out.cut || !t.done;
    }
    out.cost /= static_cast<double>(seeds);
    out.steps /= static_cast<double>(seeds);
  }
}

const char* rolloutTerminalName(RolloutTerminal terminal) noexcept {
  return terminal == RolloutTerminal::OwnRate ? "own-rate" : "decision-rate";
}

RolloutTerminal parseRolloutTerminal(std::string_view text, std::string_view what) {
  if (text == "own-rate") return RolloutTerminal::OwnRate;
  if (text == "decision-rate") return RolloutTerminal::DecisionRate;
  throw ParameterError(std::string(what), std::string(text), "own-rate or decision-rate");
}

int cheapestCandidate(std::span<const Candidate> candidates, std::span<const RolloutCost> costs,
                      int preferred) {
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  const auto better = [&](int i) {
    const double c = costs[static_cast<std::size_t>(i)].cost;
    return candidates[static_cast<std::size_t>(i)].reachable && std::isfinite(c) && c < best_cost;
  };
  if (preferred >= 0 && static_cast<std::size_t>(preferred) < candidates.size() &&
      better(preferred)) {
    best = preferred;
    best_cost = costs[static_cast<std::size_t>(preferred)].cost;
  }
  for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
    if (better(i)) {
      best = i;
      best_cost = costs[static_cast<std::size_t>(i)].cost;
    }
  }
  return best;
}

}  // namespace scout

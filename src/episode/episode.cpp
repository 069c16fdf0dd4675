#include "scout/episode/episode.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "scout/core/error.hpp"
#include "scout/grid/motion.hpp"

namespace scout {

const char* toString(ExecutionMode mode) noexcept {
  return mode == ExecutionMode::FollowPath ? "follow" : "receding";
}

ExecutionMode parseExecutionMode(const std::string& name) {
  if (name == "follow") return ExecutionMode::FollowPath;
  if (name == "receding") return ExecutionMode::RecedingHorizon;
  throw ParameterError("replan", name, "one of: follow, receding");
}

void EpisodeParams::validate() const {
  sensor.validate(connectivity);
  if (max_steps != 0)
    requireInRange<std::int64_t>("max_steps", max_steps, 1, std::int64_t{1} << 40);
}

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void checkStart(const OccupancyGrid& truth, Cell start) {
  if (!truth.contains(start) || truth(start) != CellState::Free) {
    std::ostringstream cell;
    cell << start;
    throw ParameterError("start", cell.str(),
                         truth.contains(start) ? "a free cell (this one is inside an obstacle)"
                                               : "a cell inside the map");
  }
}

}  // namespace

EpisodeRecord runEpisode(const OccupancyGrid& truth, Cell start, Planner& planner,
                         const EpisodeParams& params, EpisodeObserver* observer) {
  params.validate();
  checkStart(truth, start);
  const auto t0 = Clock::now();
  EpisodeRecord record;
  const CoverageTarget target = coverageTarget(truth, start, params.connectivity);
  record.coverable = target.coverable_count;
  record.reachable = target.reachable_count;
  std::array<std::size_t, 4> milestone{};
  for (std::size_t m = 0; m < milestone.size(); ++m) {
    milestone[m] = static_cast<std::size_t>(
        std::ceil(kCoverageMilestones[m] * static_cast<double>(target.coverable_count) - 1e-9));
  }
  const std::int64_t cap =
      params.max_steps != 0 ? params.max_steps : std::int64_t{20} * truth.width() * truth.height();

  const Footprint footprint(params.sensor);
  Belief belief(truth.width(), truth.height());
  Rng rng(params.seed);
  std::size_t covered = 0;
  const auto count = [&](Cell c) { covered += target.coverable(c); };
  Cell agent = start;
  belief.scan(truth, agent, footprint, count);
  record.trajectory.push_back(agent);
  const auto note = [&] {
    record.covered.push_back(static_cast<std::uint32_t>(covered));
    for (std::size_t m = 0; m < milestone.size(); ++m) {
      if (record.steps_to[m] < 0 && covered >= milestone[m]) record.steps_to[m] = record.steps;
    }
    if (observer) observer->onStep(belief, agent, record.steps, covered, target.coverable_count);
  };
  note();
  const auto knownPassable = [&belief](Cell c) {
    return belief.mask().contains(c) && !belief.knownOccupied(c);
  };

  Decision decision;
  while (covered < target.coverable_count) {
    if (record.steps >= cap) {
      record.failure = "step cap of " + std::to_string(cap) + " reached";
      break;
    }
    const auto td = Clock::now();
    planner.decide(PlanningContext{belief, agent, rng}, decision);
    record.decision_time_s += secondsSince(td);
    ++record.decisions;
    record.fallbacks += decision.fallback;
    record.exhaustive += decision.exhaustive;
    record.expansions += static_cast<std::int64_t>(decision.expansions);
    if (observer) observer->onDecision(decision, belief, agent, record.steps);
    const Candidate* best = decision.best();
    if (best == nullptr) {
      record.failure = "no reachable frontier with " + std::to_string(covered) + " of " +
                       std::to_string(target.coverable_count) + " cells of C explored";
      break;
    }
    for (const Cell next : best->path) {
      // The path was planned with unknown cells as free; what the agent has seen
      // since may block the next step (the cell itself, or for a diagonal step a
      // side cell it would cut past).
      if (!canStep(knownPassable, agent, next - agent)) {
        ++record.replans;
        break;
      }
      agent = next;
      ++record.steps;
      belief.scan(truth, agent, footprint, count);
      record.trajectory.push_back(agent);
      note();
      if (covered >= target.coverable_count || record.steps >= cap) break;
      if (params.mode == ExecutionMode::RecedingHorizon) break;
    }
  }
  record.success = covered >= target.coverable_count;
  record.wall_time_s = secondsSince(t0);
  if (observer) observer->onEnd(belief, agent, record);
  return record;
}

}  // namespace scout

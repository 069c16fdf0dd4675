#include "scout/episode/episode.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <sstream>
#include <utility>

#include "scout/core/error.hpp"
#include "scout/episode/episode_start.hpp"
#include "scout/episode/exploration.hpp"

namespace scout {

void checkEpisodeStart(const OccupancyGrid& truth, Cell start) {
  if (!truth.contains(start) || truth(start) != CellState::Free) {
    std::ostringstream cell;
    cell << start;
    throw ParameterError("start", cell.str(),
                         truth.contains(start) ? "a free cell (this one is inside an obstacle)"
                                               : "a cell inside the map");
  }
}

void failAtStepCap(EpisodeRecord& record, std::int64_t cap) {
  record.fail(EpisodeStatus::StepCap, "step cap of " + std::to_string(cap) + " reached");
}

void failWithoutFrontier(EpisodeRecord& record, std::size_t covered, std::size_t coverable) {
  record.fail(EpisodeStatus::NoReachableFrontier,
              "no reachable frontier with " + std::to_string(covered) + " of " +
                  std::to_string(coverable) + " cells of C explored");
}

namespace {
constexpr std::array<std::pair<EpisodeStatus, const char*>, 5> kStatusNames{{
    {EpisodeStatus::NotFinished, "not_finished"},
    {EpisodeStatus::Success, "success"},
    {EpisodeStatus::StepCap, "step_cap"},
    {EpisodeStatus::NoReachableFrontier, "no_reachable_frontier"},
    {EpisodeStatus::NoStartCell, "no_start_cell"},
}};
}  // namespace

const char* toString(EpisodeStatus status) noexcept {
  for (const auto& [s, name] : kStatusNames) {
    if (s == status) return name;
  }
  return "unknown";
}

std::optional<EpisodeStatus> parseEpisodeStatus(std::string_view name) noexcept {
  for (const auto& [s, n] : kStatusNames) {
    if (name == n) return s;
  }
  return std::nullopt;
}

void EpisodeRecord::fail(EpisodeStatus why, std::string detail) {
  status = why;
  failure = std::move(detail);
}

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
  requireInRange<std::int64_t>("done_unexplored", done_unexplored, 0, std::int64_t{1} << 40);
}

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

EpisodeRecord runEpisode(const OccupancyGrid& truth, Cell start, Planner& planner,
                         const EpisodeParams& params, EpisodeObserver* observer) {
  params.validate();
  checkEpisodeStart(truth, start);
  const auto t0 = Clock::now();
  EpisodeRecord record;
  const CoverageTarget target = coverageTarget(truth, start, params.connectivity,
                                               static_cast<std::size_t>(params.done_unexplored));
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
  Exploration world(truth, target, footprint, start);
  Rng rng(params.seed);
  record.trajectory.push_back(start);
  const auto note = [&](const Exploration& at) {
    record.covered.push_back(static_cast<std::uint32_t>(at.covered()));
    for (std::size_t m = 0; m < milestone.size(); ++m) {
      if (record.steps_to[m] < 0 && at.covered() >= milestone[m]) record.steps_to[m] = at.steps();
    }
    if (observer) {
      observer->onStep(at.belief(), at.agent(), at.steps(), at.covered(), target.coverable_count);
    }
  };
  note(world);
  const auto onStep = [&](const Exploration& at) {
    record.steps = at.steps();
    record.diagonal_steps = at.diagonalSteps();
    record.trajectory.push_back(at.agent());
    note(at);
  };

  Decision decision;
  while (!world.done()) {
    if (world.steps() >= cap) {
      failAtStepCap(record, cap);
      break;
    }
    const auto td = Clock::now();
    planner.decide(PlanningContext{world.belief(), world.agent(), rng}, decision);
    record.decision_time_s += secondsSince(td);
    ++record.decisions;
    record.fallbacks += decision.fallback;
    record.exhaustive += decision.exhaustive;
    record.expansions += static_cast<std::int64_t>(decision.expansions);
    if (observer) observer->onDecision(decision, world.belief(), world.agent(), world.steps());
    const Candidate* best = decision.best();
    if (best == nullptr) {
      failWithoutFrontier(record, world.covered(), target.coverable_count);
      break;
    }
    const PathEnd end =
        world.follow(best->path, cap, params.mode == ExecutionMode::RecedingHorizon, onStep);
    record.replans += end == PathEnd::Blocked;
  }
  if (world.done()) record.status = EpisodeStatus::Success;
  record.wall_time_s = secondsSince(t0);
  if (observer) observer->onEnd(world.belief(), world.agent(), record);
  return record;
}

}  // namespace scout

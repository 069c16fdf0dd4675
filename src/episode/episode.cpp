#include "scout/episode/episode.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <utility>

#include "scout/core/error.hpp"
#include "scout/episode/episode_start.hpp"
#include "scout/episode/stepper.hpp"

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

EpisodeRecord runEpisode(const OccupancyGrid& truth, Cell start, Planner& planner,
                         const EpisodeParams& params, EpisodeObserver* observer) {
  EpisodeStepper stepper(truth, start, planner, params, observer);
  while (!stepper.done()) {
    const Decision& decision = stepper.decide();
    if (stepper.done()) break;
    stepper.follow(static_cast<std::size_t>(decision.chosen));
  }
  return stepper.releaseRecord();
}

}  // namespace scout

#include "scout/episode/stepper.hpp"

#include <chrono>
#include <cmath>

#include "scout/core/error.hpp"
#include "scout/episode/episode_start.hpp"
#include "scout/search/passability.hpp"

// The one episode loop's bookkeeping: runEpisode (episode.cpp) is this
// stepper following the planner's choice at every decision.

namespace scout {

namespace {

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

const OccupancyGrid& checkedStart(const OccupancyGrid& truth, Cell start,
                                  const EpisodeParams& params) {
  params.validate();
  checkEpisodeStart(truth, start);
  return truth;
}

}  // namespace

EpisodeStepper::EpisodeStepper(const OccupancyGrid& truth, Cell start, Planner& planner,
                               const EpisodeParams& params, EpisodeObserver* observer)
    : started_s_(nowSeconds()),
      truth_(checkedStart(truth, start, params)),
      planner_(planner),
      observer_(observer),
      params_(params),
      target_(coverageTarget(truth_, start, params.connectivity,
                             static_cast<std::size_t>(params.done_unexplored))),
      footprint_(params.sensor),
      rng_(params.seed),
      astar_(search::SearchOptions{params.connectivity}) {
  world_.emplace(truth_, target_, footprint_, start);
  record_.coverable = target_.coverable_count;
  record_.reachable = target_.reachable_count;
  for (std::size_t m = 0; m < milestone_.size(); ++m) {
    milestone_[m] = static_cast<std::size_t>(
        std::ceil(kCoverageMilestones[m] * static_cast<double>(target_.coverable_count) - 1e-9));
  }
  cap_ = stepCap(params.max_steps, truth_.width(), truth_.height());
  record_.trajectory.push_back(start);
  note();
  if (world_->done()) finish();
}

void EpisodeStepper::note() {
  record_.covered.push_back(static_cast<std::uint32_t>(world_->covered()));
  for (std::size_t m = 0; m < milestone_.size(); ++m) {
    if (record_.steps_to[m] < 0 && world_->covered() >= milestone_[m]) {
      record_.steps_to[m] = world_->steps();
    }
  }
  if (observer_ != nullptr) {
    observer_->onStep(world_->belief(), world_->agent(), world_->steps(), world_->covered(),
                      target_.coverable_count);
  }
}

void EpisodeStepper::finish() {
  done_ = true;
  pending_ = false;
  if (world_->done()) record_.status = EpisodeStatus::Success;
  record_.wall_time_s = nowSeconds() - started_s_;
  if (observer_ != nullptr) observer_->onEnd(world_->belief(), world_->agent(), record_);
}

const Decision& EpisodeStepper::decide() {
  if (done_) throw Error("EpisodeStepper::decide: the episode is over");
  if (world_->steps() >= cap_) {
    failAtStepCap(record_, cap_);
    capped_ = true;
    finish();
    decision_.clear();
    decision_.candidates.clear();
    return decision_;
  }
  const double t0 = nowSeconds();
  planner_.decide(PlanningContext{world_->belief(), world_->agent(), rng_}, decision_);
  record_.decision_time_s += nowSeconds() - t0;
  ++record_.decisions;
  record_.fallbacks += decision_.fallback;
  record_.exhaustive += decision_.exhaustive;
  record_.expansions += static_cast<std::int64_t>(decision_.expansions);
  if (observer_ != nullptr) {
    observer_->onDecision(decision_, world_->belief(), world_->agent(), world_->steps());
  }
  if (decision_.best() == nullptr) {
    failWithoutFrontier(record_, world_->covered(), target_.coverable_count);
    finish();
    return decision_;
  }
  pending_ = true;
  return decision_;
}

std::int64_t EpisodeStepper::follow(std::size_t index) {
  if (!pending_) throw Error("EpisodeStepper::follow: no decision to act on (call decide first)");
  if (index >= decision_.candidates.size()) {
    throw ParameterError(
        "action", std::to_string(index),
        "a candidate index in [0, " + std::to_string(decision_.candidates.size()) + ")");
  }
  pending_ = false;
  return walk(decision_.candidates[index].path);
}

std::int64_t EpisodeStepper::goTo(Cell target) {
  if (done_) throw Error("EpisodeStepper::goTo: the episode is over");
  pending_ = false;
  const Belief& belief = world_->belief();
  if (!truth_.contains(target) || belief.knownOccupied(target) || target == world_->agent()) {
    return -1;
  }
  passable_ = search::makePassability(belief.map(), search::UnknownPolicy::Free);
  astar_.find(passable_, world_->agent(), target, path_);
  if (!path_.found()) return -1;
  return walk(path_.path);
}

std::int64_t EpisodeStepper::walk(const std::vector<Cell>& path) {
  const std::int64_t before = world_->steps();
  const PathEnd end = world_->follow(path, cap_, params_.mode == ExecutionMode::RecedingHorizon,
                                     [this](const Exploration& at) {
                                       record_.steps = at.steps();
                                       record_.diagonal_steps = at.diagonalSteps();
                                       record_.trajectory.push_back(at.agent());
                                       note();
                                     });
  record_.replans += end == PathEnd::Blocked;
  if (world_->done()) {
    finish();
  } else if (world_->steps() >= cap_) {
    // runEpisode notices the cap at its next decision; the stepper ends here so
    // that a caller sees the truncation with the step that caused it.
    failAtStepCap(record_, cap_);
    capped_ = true;
    finish();
  }
  return world_->steps() - before;
}

}  // namespace scout

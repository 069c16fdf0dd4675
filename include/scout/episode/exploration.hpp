#pragma once
/// An episode in progress: the belief, the agent, the explored cells of C and
/// the steps taken, on one map. runEpisode drives one from the start cell;
/// rollouts (rollout/) drive copies of it from a decision's state, on the true
/// map or on a hypothesised one. Both move the agent only through follow(), so
/// a rollout steps exactly as a real episode does.

#include <cstddef>
#include <cstdint>
#include <span>

#include "scout/grid/motion.hpp"
#include "scout/world/belief.hpp"
#include "scout/world/coverage.hpp"
#include "scout/world/sensor.hpp"

namespace scout {

/// Why follow() stopped.
enum class PathEnd : std::uint8_t {
  Completed,  ///< every cell of the path was reached
  Blocked,    ///< the next step is blocked by what the agent has seen (a replan)
  Covered,    ///< every cell of C is explored
  Cap,        ///< the step cap was reached
  OneStep,    ///< one step was taken and the caller asked for only one
};

class Exploration {
 public:
  /// Starts at `agent` with an empty belief and scans once. `map` and `target`
  /// must outlive the exploration.
  Exploration(const OccupancyGrid& map, const CoverageTarget& target, const Footprint& footprint,
              Cell agent);
  /// Continues from a given belief (copied) and agent; the explored cells of C
  /// are counted from the belief's mask. No scan is made (the next scan, after
  /// the first step, takes that step's heading).
  Exploration(const OccupancyGrid& map, const CoverageTarget& target, const Footprint& footprint,
              const Belief& belief, Cell agent);

  [[nodiscard]] const Belief& belief() const noexcept { return belief_; }
  [[nodiscard]] Cell agent() const noexcept { return agent_; }
  /// Direction of the last step (kInitialHeading before the first).
  [[nodiscard]] Cell heading() const noexcept { return heading_; }
  [[nodiscard]] std::size_t covered() const noexcept { return covered_; }
  [[nodiscard]] std::int64_t steps() const noexcept { return steps_; }
  /// Diagonal steps among steps() (8-connected motion).
  [[nodiscard]] std::int64_t diagonalSteps() const noexcept { return diagonal_steps_; }
  /// By the target's end rule (CoverageTarget::done_unexplored).
  [[nodiscard]] bool done() const noexcept {
    return target_.done_unexplored == 0
               ? covered_ >= target_.coverable_count
               : target_.coverable_free_count - covered_free_ <= target_.done_unexplored;
  }
  [[nodiscard]] const CoverageTarget& target() const noexcept { return target_; }

  /// Follows `path` (start excluded) step by step, scanning the map after each
  /// step, until one of the PathEnd reasons; `cap` is the total step count at
  /// which it stops. on_step(*this) is called after every step.
  template <typename OnStep>
  PathEnd follow(std::span<const Cell> path, std::int64_t cap, bool one_step,
                 const OnStep& on_step) {
    const auto knownPassable = [this](Cell c) {
      return belief_.mask().contains(c) && !belief_.knownOccupied(c);
    };
    for (const Cell next : path) {
      // The path was planned with unknown cells as free; what the agent has seen
      // since may block the next step (the cell itself, or for a diagonal step a
      // side cell it would cut past).
      if (!canStep(knownPassable, agent_, next - agent_)) return PathEnd::Blocked;
      heading_ = next - agent_;
      agent_ = next;
      ++steps_;
      diagonal_steps_ += heading_.x != 0 && heading_.y != 0;
      scanHere();
      on_step(*this);
      if (done()) return PathEnd::Covered;
      if (steps_ >= cap) return PathEnd::Cap;
      if (one_step) return PathEnd::OneStep;
    }
    return PathEnd::Completed;
  }
  PathEnd follow(std::span<const Cell> path, std::int64_t cap, bool one_step = false) {
    return follow(path, cap, one_step, [](const Exploration&) {});
  }

 private:
  void scanHere();

  const OccupancyGrid& map_;
  const CoverageTarget& target_;
  const Footprint& footprint_;
  Belief belief_;
  Cell agent_;
  Cell heading_ = kInitialHeading;
  std::size_t covered_ = 0;
  std::size_t covered_free_ = 0;
  std::int64_t steps_ = 0;
  std::int64_t diagonal_steps_ = 0;
  /// Square footprint without occlusion: scans after a step look at the
  /// step's leading edge only, once the square around the agent is known to
  /// be explored (after the first full scan).
  bool square_edges_ = false;
  bool square_explored_ = false;
};

}  // namespace scout

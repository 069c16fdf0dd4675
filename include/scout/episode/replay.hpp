#pragma once
/// Rebuilds the agent's belief at any step of a finished episode from its
/// trajectory (the sensor is deterministic), so pictures can be drawn after the
/// run without storing a copy of the belief per step.

#include <cstdint>
#include <vector>

#include "scout/world/belief.hpp"

namespace scout {

class EpisodeReplay {
 public:
  /// `truth` and `trajectory` must outlive the replay; `trajectory[0]` is the start.
  EpisodeReplay(const OccupancyGrid& truth, const std::vector<Cell>& trajectory,
                const SensorModel& sensor);

  /// Moves forward to `step` (clamped to the last step); never backwards.
  void advanceTo(std::int64_t step);
  [[nodiscard]] std::int64_t step() const noexcept { return step_; }
  [[nodiscard]] std::int64_t lastStep() const noexcept {
    return static_cast<std::int64_t>(trajectory_.size()) - 1;
  }
  [[nodiscard]] const Belief& belief() const noexcept { return belief_; }
  [[nodiscard]] Cell agent() const noexcept { return trajectory_[static_cast<std::size_t>(step_)]; }

 private:
  const OccupancyGrid& truth_;
  const std::vector<Cell>& trajectory_;
  Footprint footprint_;
  Belief belief_;
  std::int64_t step_ = 0;
};

}  // namespace scout

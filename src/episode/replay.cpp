#include "scout/episode/replay.hpp"

#include <algorithm>

#include "scout/core/error.hpp"

namespace scout {

EpisodeReplay::EpisodeReplay(const OccupancyGrid& truth, const std::vector<Cell>& trajectory,
                             const SensorModel& sensor)
    : truth_(truth),
      trajectory_(trajectory),
      footprint_(sensor),
      belief_(truth.width(), truth.height()) {
  if (trajectory.empty()) throw Error("EpisodeReplay: empty trajectory");
  belief_.scan(truth_, trajectory_.front(), footprint_);
}

void EpisodeReplay::advanceTo(std::int64_t step) {
  step = std::min(step, lastStep());
  while (step_ < step) {
    ++step_;
    const auto at = static_cast<std::size_t>(step_);
    belief_.scan(truth_, trajectory_[at], trajectory_[at] - trajectory_[at - 1], footprint_);
  }
}

}  // namespace scout

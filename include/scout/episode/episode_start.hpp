#pragma once
/// The rule for an episode's start cell, shared by runEpisode and EpisodeStepper.

#include "scout/grid/cell.hpp"
#include "scout/grid/grid.hpp"

namespace scout {

/// Throws ParameterError naming "start" unless `start` is a free cell of `truth`.
void checkEpisodeStart(const OccupancyGrid& truth, Cell start);

}  // namespace scout

#pragma once
/// The rules shared by runEpisode and EpisodeStepper: the start cell, and how
/// an episode that cannot finish ends.

#include <cstddef>
#include <cstdint>

#include "scout/episode/episode.hpp"
#include "scout/grid/cell.hpp"
#include "scout/grid/grid.hpp"

namespace scout {

/// Throws ParameterError naming "start" unless `start` is a free cell of `truth`.
void checkEpisodeStart(const OccupancyGrid& truth, Cell start);

/// Ends `record` as EpisodeStatus::StepCap at `cap` [steps].
void failAtStepCap(EpisodeRecord& record, std::int64_t cap);
/// Ends `record` as EpisodeStatus::NoReachableFrontier with `covered` of
/// `coverable` cells of C explored.
void failWithoutFrontier(EpisodeRecord& record, std::size_t covered, std::size_t coverable);

}  // namespace scout

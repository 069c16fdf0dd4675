#pragma once
/// Replaying a walk through the episode's own scan (Exploration::follow), the
/// check every upper bound passes before it is reported.

#include <cstddef>
#include <cstdint>
#include <span>

#include "scout/optimum/coverage_problem.hpp"

namespace scout::optimum {

/// What an episode that walked `walk` would have explored.
struct WalkReplay {
  bool complete = false;            ///< the end rule was met
  std::int64_t steps_to_done = -1;  ///< first step meeting the end rule [steps], -1 never
  std::int64_t steps = 0;           ///< steps of the walk [steps]
  std::int64_t diagonal_steps = 0;  ///< of which diagonal (up to steps_to_done when complete)
  std::size_t covered = 0;          ///< explored cells of C at the end [cells]
};

/// Replays `walk` (walk[0] must be the problem's start) with the scans an
/// episode takes: the start's with the initial heading, then one after every
/// step heading along it. Throws scout::Error when walk[0] is not the start or
/// a step is not a legal move on the truth.
WalkReplay replayWalk(const CoverageProblem& problem, std::span<const Cell> walk);

}  // namespace scout::optimum

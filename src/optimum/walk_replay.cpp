#include "scout/optimum/walk_replay.hpp"

#include <limits>
#include <sstream>

#include "scout/core/error.hpp"
#include "scout/episode/exploration.hpp"
#include "scout/grid/motion.hpp"

namespace scout::optimum {

WalkReplay replayWalk(const CoverageProblem& problem, std::span<const Cell> walk) {
  if (walk.empty() || !(walk.front() == problem.start())) {
    throw Error("replayWalk: the walk must begin at the start cell");
  }
  const OccupancyGrid& truth = problem.truth();
  const auto passable = [&truth](Cell c) {
    return truth.contains(c) && truth(c) == CellState::Free;
  };
  for (std::size_t i = 1; i < walk.size(); ++i) {
    const Cell step = walk[i] - walk[i - 1];
    bool legal = false;
    for (int k = 0; k < neighbourCount(problem.connectivity()); ++k) {
      legal = legal || kNeighbourOffsets[static_cast<std::size_t>(k)] == step;
    }
    if (!legal || !canStep(passable, walk[i - 1], step)) {
      std::ostringstream what;
      what << "replayWalk: step " << i << " from " << walk[i - 1] << " to " << walk[i]
           << " is not a legal move";
      throw Error(what.str());
    }
  }
  Exploration world(truth, problem.target(), problem.footprint(), walk.front());
  WalkReplay replay;
  replay.steps = static_cast<std::int64_t>(walk.size()) - 1;
  if (world.done()) {
    replay.steps_to_done = 0;
  } else {
    world.follow(walk.subspan(1), std::numeric_limits<std::int64_t>::max());
    if (world.done()) replay.steps_to_done = world.steps();
  }
  replay.complete = world.done();
  replay.diagonal_steps = world.diagonalSteps();
  replay.covered = world.covered();
  return replay;
}

}  // namespace scout::optimum

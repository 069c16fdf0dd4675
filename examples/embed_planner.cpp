// Embedding scout: generate a map, run the paper's planner, then drive a
// planner decision by decision as a robot's own loop would.
#include <iostream>

#include "scout/episode/episode.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"

int main() {
  using namespace scout;

  // A whole episode in three calls.
  RandomRectanglesParams map_params;
  map_params.width = map_params.height = 60;
  const OccupancyGrid truth = generateRandomRectangles(map_params, /*seed=*/7);
  const Cell start = *drawStartCell(truth, /*seed=*/7);
  EpisodeParams episode;  // square sensor r = 3, 4-connected, follow the whole path
  auto planner = makePlanner(defaultPlannerConfig("paper"), episode.sensor);
  const EpisodeRecord record = runEpisode(truth, start, *planner, episode);
  std::cout << (record.success() ? "coverage complete" : "failed: " + record.failure) << " in "
            << record.steps << " steps, " << record.decisions << " decisions, "
            << record.meanDecisionTimeUs() << " us per decision\n";

  // Or one decision at a time against your own belief (here: after one scan).
  Belief belief(truth.width(), truth.height());
  const Footprint footprint(episode.sensor);
  belief.scan(truth, start, footprint);
  Rng rng(1);
  const Decision decision = planner->decide(PlanningContext{belief, start, rng});
  if (const Candidate* best = decision.best()) {
    std::cout << "next goal " << best->point << ", " << best->path.size() << " steps, H1 "
              << best->h1 << ", H4 " << best->h4 << '\n';
  }
  return record.success() ? 0 : 1;
}

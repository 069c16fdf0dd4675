// Uses each installed library once: a generated map and an episode (core),
// the map written and read back as PNG (io), a picture of it (viz).
#include <filesystem>
#include <iostream>

#include "scout/core/version.hpp"
#include "scout/episode/episode.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/start_cell.hpp"
#include "scout/io/map_file.hpp"
#include "scout/planner/planner_registry.hpp"
#include "scout/rollout/planner_factory.hpp"
#include "scout/viz/episode_frame.hpp"
#include "scout/viz/image.hpp"

int main(int argc, char** argv) {
  using namespace scout;
  if (argc != 2) return 2;
  const std::filesystem::path out(argv[1]);
  RandomRectanglesParams params;
  params.width = params.height = 30;
  const OccupancyGrid truth = generateRandomRectangles(params, 7);
  const Cell start = *drawStartCell(truth, startCellSeed(7));
  EpisodeParams episode;
  auto planner = makePlanner(defaultPlannerConfig("cost-utility"), episode.sensor);
  const EpisodeRecord record = runEpisode(truth, start, *planner, episode);
  io::writeMap(out / "map.png", truth);
  const bool same = io::readTruthMap(out / "map.png") == truth;
  viz::writePng(out / "truth.png", viz::renderTruth(truth));
  std::cout << "scout " << kVersion << ": " << toString(record.status) << " in " << record.steps
            << " steps; map.png read back " << (same ? "equal" : "DIFFERENT") << '\n';
  return record.success() && same ? 0 : 1;
}

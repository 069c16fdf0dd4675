#pragma once
/// Episode pictures drawn as the paper draws them: occupied white, unexplored
/// black, explored free green, the agent blue; frontier points and the chosen
/// path optionally overlaid.

#include <vector>

#include "scout/grid/grid.hpp"
#include "scout/viz/image.hpp"

namespace scout::viz {

struct FramePalette {
  Rgb occupied{255, 255, 255};
  Rgb unexplored{0, 0, 0};
  Rgb explored_free{0, 170, 0};
  Rgb agent{40, 90, 255};
  Rgb frontier{255, 200, 0};
  Rgb candidate{255, 60, 60};
  Rgb path{0, 230, 230};
  Rgb trail{0, 110, 0};
  Rgb truth_free{128, 128, 128};  ///< free cells in renderTruth
};

/// What to overlay on a frame; empty vectors draw nothing.
struct FrameOverlay {
  std::vector<Cell> frontier;    ///< all frontier cells
  std::vector<Cell> candidates;  ///< the sampled frontier points
  std::vector<Cell> path;        ///< the chosen path
  std::vector<Cell> trail;       ///< cells visited so far
};

/// One pixel per cell: `known` is the agent's map (Unknown where unexplored).
/// Overlays are drawn in the order trail, frontier, path, candidates, then the
/// agent on top; cells outside the map are skipped.
Image renderBelief(const Grid<CellState>& known, Cell agent, const FrameOverlay& overlay = {},
                   const FramePalette& palette = {});

/// The truth map alone (occupied white, free grey), for reference pictures.
Image renderTruth(const OccupancyGrid& truth, const FramePalette& palette = {});

}  // namespace scout::viz

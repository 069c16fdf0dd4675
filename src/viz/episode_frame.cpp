#include "scout/viz/episode_frame.hpp"

namespace scout::viz {
namespace {

void paint(Image& image, const std::vector<Cell>& cells, Rgb colour) {
  for (Cell c : cells) {
    if (image.contains(c)) image(c) = colour;
  }
}

Rgb stateColour(CellState state, Rgb unknown, Rgb free, Rgb occupied) {
  switch (state) {
    case CellState::Free:
      return free;
    case CellState::Occupied:
      return occupied;
    case CellState::Unknown:
      break;
  }
  return unknown;
}

Image render(const Grid<CellState>& grid, Rgb unknown, Rgb free, Rgb occupied) {
  Image image(grid.width(), grid.height());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    image[i] = stateColour(grid[i], unknown, free, occupied);
  }
  return image;
}

}  // namespace

Image renderBelief(const Grid<CellState>& known, Cell agent, const FrameOverlay& overlay,
                   const FramePalette& palette) {
  Image image = render(known, palette.unexplored, palette.explored_free, palette.occupied);
  paint(image, overlay.trail, palette.trail);
  paint(image, overlay.frontier, palette.frontier);
  paint(image, overlay.path, palette.path);
  paint(image, overlay.candidates, palette.candidate);
  if (image.contains(agent)) image(agent) = palette.agent;
  return image;
}

Image renderTruth(const OccupancyGrid& truth, const FramePalette& palette) {
  return render(truth, palette.unexplored, palette.truth_free, palette.occupied);
}

}  // namespace scout::viz

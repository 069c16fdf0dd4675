#include "scout/viz/episode_frame.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace scout::viz {
namespace {

// '?' unknown, '#' occupied, anything else free.
Grid<CellState> knownGrid(std::initializer_list<std::string> rows) {
  const std::vector<std::string> lines(rows);
  Grid<CellState> grid(static_cast<int>(lines.front().size()), static_cast<int>(lines.size()));
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const Cell c = grid.cell(i);
    const char mark = lines[static_cast<std::size_t>(c.y)][static_cast<std::size_t>(c.x)];
    grid[i] = mark == '?'   ? CellState::Unknown
              : mark == '#' ? CellState::Occupied
                            : CellState::Free;
  }
  return grid;
}

// The expected picture as letters: U unexplored, O occupied, F free, T trail,
// R frontier, P path, C candidate, A agent.
void expectColours(const Image& image, std::initializer_list<std::string> rows,
                   const FramePalette& palette) {
  const std::vector<std::string> lines(rows);
  ASSERT_EQ(image.height(), static_cast<int>(lines.size()));
  ASSERT_EQ(image.width(), static_cast<int>(lines.front().size()));
  for (std::size_t i = 0; i < image.size(); ++i) {
    const Cell c = image.cell(i);
    Rgb expected;
    switch (lines[static_cast<std::size_t>(c.y)][static_cast<std::size_t>(c.x)]) {
      case 'U':
        expected = palette.unexplored;
        break;
      case 'O':
        expected = palette.occupied;
        break;
      case 'F':
        expected = palette.explored_free;
        break;
      case 'T':
        expected = palette.trail;
        break;
      case 'R':
        expected = palette.frontier;
        break;
      case 'P':
        expected = palette.path;
        break;
      case 'C':
        expected = palette.candidate;
        break;
      case 'A':
        expected = palette.agent;
        break;
      default:
        FAIL() << "bad mark";
    }
    EXPECT_EQ(image[i], expected) << "at " << c;
  }
}

const Grid<CellState> kKnown = knownGrid({
    "#####?",
    "#....?",
    "#.#..?",
    "######",
});

TEST(RenderBelief, ColoursCellsByState) {
  const FramePalette palette;
  expectColours(renderBelief(kKnown, Cell{1, 1}),
                {
                    "OOOOOU",
                    "OAFFFU",
                    "OFOFFU",
                    "OOOOOO",
                },
                palette);
}

TEST(RenderBelief, DrawsOverlaysInOrderWithTheAgentOnTop) {
  FrameOverlay overlay;
  overlay.trail = {{1, 2}, {1, 1}, {2, 1}, {3, 1}};
  overlay.frontier = {{4, 1}, {4, 2}, {3, 1}, {-1, 0}, {9, 9}};
  overlay.path = {{3, 1}, {4, 1}, {3, 2}};
  overlay.candidates = {{4, 1}, {1, 1}};
  const FramePalette palette;
  expectColours(renderBelief(kKnown, Cell{1, 1}, overlay),
                {
                    "OOOOOU",
                    "OATPCU",
                    "OTOPRU",
                    "OOOOOO",
                },
                palette);
}

TEST(RenderBelief, UsesTheGivenPaletteAndSkipsAnAgentOffTheMap) {
  FramePalette palette;
  palette.occupied = {1, 1, 1};
  palette.unexplored = {2, 2, 2};
  palette.explored_free = {3, 3, 3};
  expectColours(renderBelief(kKnown, Cell{-1, 7}, {}, palette),
                {
                    "OOOOOU",
                    "OFFFFU",
                    "OFOFFU",
                    "OOOOOO",
                },
                palette);
}

TEST(RenderTruth, DrawsOccupiedWhiteAndFreeGrey) {
  const OccupancyGrid truth = knownGrid({"#.", ".#"});
  const FramePalette palette;
  const Image image = renderTruth(truth);
  EXPECT_EQ(image(Cell{0, 0}), palette.occupied);
  EXPECT_EQ(image(Cell{1, 0}), palette.truth_free);
  EXPECT_EQ(image(Cell{0, 1}), palette.truth_free);
  EXPECT_EQ(image(Cell{1, 1}), palette.occupied);
  EXPECT_EQ(palette.truth_free, (Rgb{128, 128, 128}));
}

}  // namespace
}  // namespace scout::viz

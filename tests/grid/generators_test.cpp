#include <gtest/gtest.h>

#include "scout/core/error.hpp"
#include "scout/grid/components.hpp"
#include "scout/grid/maze_generator.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/rooms_generator.hpp"
#include "support/ascii_grid.hpp"

namespace scout {
namespace {

using testing::countState;

double occupiedFraction(const OccupancyGrid& grid) {
  return static_cast<double>(countState(grid, CellState::Occupied)) /
         static_cast<double>(grid.size());
}

std::uint64_t fnv1a(const OccupancyGrid& grid) {
  std::uint64_t h = 14695981039346656037ULL;
  for (CellState s : grid) {
    h ^= static_cast<std::uint8_t>(s);
    h *= 1099511628211ULL;
  }
  return h;
}

TEST(RandomRectangles, SameSeedSameMapDifferentSeedDifferentMap) {
  RandomRectanglesParams p;
  EXPECT_EQ(generateRandomRectangles(p, 11), generateRandomRectangles(p, 11));
  EXPECT_FALSE(generateRandomRectangles(p, 11) == generateRandomRectangles(p, 12));
}

TEST(RandomRectangles, DensityReachedWithBoundedOvershoot) {
  RandomRectanglesParams p;
  p.width = 80;
  p.height = 60;
  p.density_min = p.density_max = 0.3;
  p.max_obstacle_size = 6;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const OccupancyGrid g = generateRandomRectangles(p, seed);
    EXPECT_EQ(g.width(), 80);
    EXPECT_EQ(g.height(), 60);
    const double f = occupiedFraction(g);
    EXPECT_GE(f, 0.3);
    EXPECT_LE(f, 0.3 + 36.0 / (80 * 60));  // at most one rectangle over
  }
}

TEST(RandomRectangles, DensityDrawnFromRange) {
  RandomRectanglesParams p;
  p.density_min = 0.1;
  p.density_max = 0.4;
  double lo = 1;
  double hi = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const double f = occupiedFraction(generateRandomRectangles(p, seed));
    lo = std::min(lo, f);
    hi = std::max(hi, f);
  }
  EXPECT_GE(lo, 0.1);
  EXPECT_LE(hi, 0.4 + 64.0 / 2500);
  EXPECT_LT(lo, 0.2);
  EXPECT_GT(hi, 0.3);
}

TEST(RandomRectangles, ZeroDensityIsEmpty) {
  RandomRectanglesParams p;
  p.density_min = p.density_max = 0;
  EXPECT_EQ(countState(generateRandomRectangles(p, 3), CellState::Occupied), 0u);
}

// Pins the exact output of the specified draw order on std::mt19937_64, so a
// change of algorithm or platform that alters maps is caught.
TEST(RandomRectangles, PinnedOutput) {
  RandomRectanglesParams p;  // explicit, so that recalibrated defaults do not move the pin
  p.density_min = 0.10;
  p.density_max = 0.40;
  p.max_obstacle_size = 8;
  const OccupancyGrid g = generateRandomRectangles(p, 1);
  EXPECT_EQ(countState(g, CellState::Occupied), 356u);
  EXPECT_EQ(fnv1a(g), 996320897454322297ULL);
}

TEST(RandomRectangles, RejectsBadParameters) {
  RandomRectanglesParams p;
  p.density_max = 0.95;
  try {
    p.validate();
    FAIL() << "expected ParameterError";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "density_max");
    EXPECT_NE(std::string(e.what()).find("0.9"), std::string::npos);
  }
  p = {};
  p.width = 0;
  EXPECT_THROW(generateRandomRectangles(p, 1), ParameterError);
  p = {};
  p.density_min = 0.5;
  p.density_max = 0.4;
  EXPECT_THROW(p.validate(), ParameterError);
}

TEST(Rooms, ConnectedBuildingWithBorder) {
  RoomsParams p;
  p.width = 64;
  p.height = 48;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const OccupancyGrid g = generateRooms(p, seed);
    EXPECT_EQ(freeComponents(g).count(), 1u) << "seed " << seed;
    for (int x = 0; x < g.width(); ++x) {
      EXPECT_EQ(g(Cell{x, 0}), CellState::Occupied);
      EXPECT_EQ(g(Cell{x, g.height() - 1}), CellState::Occupied);
    }
    // Walls were added inside: more than the border is occupied.
    EXPECT_GT(countState(g, CellState::Occupied), static_cast<std::size_t>(2 * (64 + 48)));
  }
  EXPECT_EQ(generateRooms(p, 5), generateRooms(p, 5));
  EXPECT_FALSE(generateRooms(p, 5) == generateRooms(p, 6));
}

TEST(Rooms, RejectsBadParameters) {
  RoomsParams p;
  p.max_room_size = 2 * p.min_room_size;
  EXPECT_THROW(p.validate(), ParameterError);
}

TEST(Maze, PerfectMazeIsOneComponentAndATree) {
  MazeParams p;
  p.width = 41;
  p.height = 31;
  p.corridor_width = 1;
  p.wall_thickness = 1;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const OccupancyGrid g = generateMaze(p, seed);
    EXPECT_EQ(freeComponents(g).count(), 1u);
    // A perfect maze on a 20 x 15 lattice: 300 cells and 299 openings.
    EXPECT_EQ(countState(g, CellState::Free), 300u + 299u);
  }
  EXPECT_EQ(generateMaze(p, 2), generateMaze(p, 2));
  EXPECT_FALSE(generateMaze(p, 2) == generateMaze(p, 3));
}

TEST(Maze, LoopsOpenExtraWalls) {
  MazeParams p;
  p.loop_fraction = 0.5;
  MazeParams perfect;
  const auto braided = countState(generateMaze(p, 4), CellState::Free);
  EXPECT_GT(braided, countState(generateMaze(perfect, 4), CellState::Free));
  p.loop_fraction = 1.5;
  EXPECT_THROW(p.validate(), ParameterError);
}

}  // namespace
}  // namespace scout

#include "scout/world/sensor.hpp"

#include <gtest/gtest.h>

#include <set>

#include "scout/core/error.hpp"
#include "support/ascii_grid.hpp"

namespace scout {
namespace {

std::vector<Cell> visible(const Footprint& fp, const OccupancyGrid& truth, Cell agent,
                          Cell heading = kInitialHeading) {
  std::vector<Cell> seen;
  const auto blocked = [&truth](Cell c) { return truth(c) == CellState::Occupied; };
  fp.forEachVisible(truth.width(), truth.height(), agent, heading, blocked,
                    [&seen](Cell c) { seen.push_back(c); });
  return seen;
}

// The seen cells as a picture: 'o' seen, 'A' the agent, '.' not seen.
std::vector<std::string> picture(const OccupancyGrid& truth, const std::vector<Cell>& seen,
                                 Cell agent) {
  std::vector<std::string> rows(static_cast<std::size_t>(truth.height()),
                                std::string(static_cast<std::size_t>(truth.width()), '.'));
  for (const Cell c : seen)
    rows[static_cast<std::size_t>(c.y)][static_cast<std::size_t>(c.x)] = 'o';
  rows[static_cast<std::size_t>(agent.y)][static_cast<std::size_t>(agent.x)] = 'A';
  return rows;
}

SensorModel laser(double range, double fov, int beams, double noise = 0, std::uint64_t seed = 0) {
  SensorModel m;
  m.shape = SensorShape::Laser;
  m.laser = LaserParams{range, fov, beams, noise, seed};
  return m;
}

// Three beams over 90 degrees at -30, 0 and +30 degrees from the heading, range
// 3.3 cells. Heading east from (1, 3): the 0 degree beam enters (2, 3), (3, 3)
// (a wall: seen, and it stops there); +30 degrees (y grows downwards) enters
// (2, 3), (2, 4), (3, 4) (a wall); -30 degrees (2, 3), (2, 2), (3, 2), (4, 2),
// (4, 1) (at 3.0; the next cell would be at 4.04). Plus the contact ring.
TEST(Laser, FootprintOnAHandDrawnMapCellForCell) {
  const auto truth = testing::asciiGrid({
      ".......",
      ".......",
      ".......",
      "...#...",
      "...#...",
      ".......",
      ".......",
  });
  const Footprint fp(laser(3.3, 90, 3));
  const Cell east_agent{1, 3};
  EXPECT_EQ(picture(truth, visible(fp, truth, east_agent, {1, 0}), east_agent),
            (std::vector<std::string>{
                ".......",
                "....o..",
                "ooooo..",
                "oAoo...",
                "oooo...",
                ".......",
                ".......",
            }));
  // The same laser heading west from (5, 3): the picture mirrored.
  const Cell west_agent{5, 3};
  EXPECT_EQ(picture(truth, visible(fp, truth, west_agent, {-1, 0}), west_agent),
            (std::vector<std::string>{
                ".......",
                "..o....",
                "..ooooo",
                "...ooAo",
                "...oooo",
                ".......",
                ".......",
            }));
  // Before the first step the heading is east ({0, 0} means the same).
  EXPECT_EQ(visible(fp, truth, east_agent, {0, 0}), visible(fp, truth, east_agent, {1, 0}));
}

TEST(Laser, FullCircleSeesTheDiscInTheOpenAndNothingPastAWall) {
  const OccupancyGrid open(21, 21, CellState::Free);
  const Footprint fp(laser(5, 360, 720));
  const Cell agent{10, 10};
  std::set<std::pair<int, int>> seen;
  for (const Cell c : visible(fp, open, agent, {0, 1})) seen.insert({c.x, c.y});
  // Every cell whose centre is within 4.5 cells is crossed by some beam.
  for (int y = 0; y < 21; ++y) {
    for (int x = 0; x < 21; ++x) {
      const int dx = x - 10;
      const int dy = y - 10;
      if (dx * dx + dy * dy <= 20) {
        EXPECT_TRUE(seen.count({x, y})) << x << "," << y;
      }
      if (std::max(std::abs(dx), std::abs(dy)) > 5) {
        EXPECT_FALSE(seen.count({x, y}));
      }
    }
  }
  // A wall column at x = 12 hides everything beyond it.
  OccupancyGrid walled = open;
  for (int y = 0; y < 21; ++y) walled(Cell{12, y}) = CellState::Occupied;
  for (const Cell c : visible(fp, walled, agent, {1, 0})) EXPECT_LE(c.x, 12);
}

TEST(Laser, NoiseIsDeterministicPerPoseAndNeverSeesPastAWall) {
  auto truth = testing::asciiGrid({
      "...............",
      "...............",
      "..........#....",
      "..........#....",
      "..........#....",
      "...............",
      "...............",
  });
  const Footprint noisy(laser(6, 360, 180, 1.5, 7));
  const Footprint other_seed(laser(6, 360, 180, 1.5, 8));
  const Footprint far(laser(10.5, 360, 180));
  const Cell agent{5, 3};
  const auto a = visible(noisy, truth, agent, {1, 1});
  EXPECT_EQ(a, visible(noisy, truth, agent, {1, 1}));  // the same pose, the same ranges
  EXPECT_NE(a, visible(other_seed, truth, agent, {1, 1}));
  EXPECT_NE(a, visible(Footprint(laser(6, 360, 180)), truth, agent, {1, 1}));
  // Within what a noiseless laser at the largest range (6 + 3 * 1.5) sees.
  std::set<std::pair<int, int>> bound;
  for (const Cell c : visible(far, truth, agent, {1, 1})) bound.insert({c.x, c.y});
  for (const Cell c : a) EXPECT_TRUE(bound.count({c.x, c.y})) << c.x << "," << c.y;
}

TEST(Laser, ValidatesItsParameters) {
  EXPECT_NO_THROW(laser(40, 360, 360).validate(Connectivity::Eight));
  EXPECT_NO_THROW(laser(1, 1, 1).validate(Connectivity::Four));
  EXPECT_THROW(laser(0.5, 360, 360).validate(Connectivity::Four), ParameterError);
  EXPECT_THROW(laser(10, 0, 360).validate(Connectivity::Four), ParameterError);
  EXPECT_THROW(laser(10, 361, 360).validate(Connectivity::Four), ParameterError);
  EXPECT_THROW(laser(10, 360, 0).validate(Connectivity::Four), ParameterError);
  EXPECT_THROW(laser(10, 360, 10, 4).validate(Connectivity::Four), ParameterError);
  try {
    laser(10, 400, 10).validate(Connectivity::Four);
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "laser fov");
  }
  EXPECT_EQ(parseSensorShape("laser"), SensorShape::Laser);
  EXPECT_STREQ(toString(SensorShape::Laser), "laser");
}

TEST(Footprint, SquareIsTheChebyshevBlock) {
  const Footprint fp(SensorModel{SensorShape::Square, 3, false});
  EXPECT_EQ(fp.offsets().size(), 49u);
  EXPECT_EQ(fp.offsets().front(), (Cell{-3, -3}));
  EXPECT_EQ(fp.offsets().back(), (Cell{3, 3}));
}

TEST(Footprint, CircleIsTheEuclideanDisc) {
  const Footprint fp(SensorModel{SensorShape::Circle, 2, false});
  // Cells with dx^2 + dy^2 <= 4: 1 + 4 + 4 + 4 = 13.
  EXPECT_EQ(fp.offsets().size(), 13u);
}

TEST(Footprint, ClipsAtTheGridEdge) {
  const OccupancyGrid truth(10, 10, CellState::Free);
  const Footprint fp(SensorModel{});
  EXPECT_EQ(visible(fp, truth, Cell{0, 0}).size(), 16u);
}

TEST(Footprint, OcclusionHidesCellsBehindWalls) {
  const auto truth = testing::asciiGrid({
      ".......",
      ".......",
      ".......",
      "...#...",
      ".......",
      ".......",
      ".......",
  });
  const Footprint open(SensorModel{SensorShape::Square, 3, false});
  const Footprint sight(SensorModel{SensorShape::Square, 3, true});
  const Cell agent{3, 5};
  const auto all = visible(open, truth, agent);
  const auto seen = visible(sight, truth, agent);
  const std::set<std::pair<int, int>> seen_set = [&] {
    std::set<std::pair<int, int>> s;
    for (Cell c : seen) s.insert({c.x, c.y});
    return s;
  }();
  EXPECT_LT(seen.size(), all.size());
  EXPECT_TRUE(seen_set.count({3, 3}));   // the wall itself is seen
  EXPECT_FALSE(seen_set.count({3, 2}));  // straight behind it is not
  EXPECT_TRUE(seen_set.count({0, 2}));   // off to the side the ray is clear
}

TEST(SensorModel, ValidatesRadiusAndMotionNeighbourhood) {
  EXPECT_NO_THROW((SensorModel{SensorShape::Square, 1, false}.validate(Connectivity::Eight)));
  EXPECT_THROW((SensorModel{SensorShape::Square, 0, false}.validate(Connectivity::Four)),
               ParameterError);
  EXPECT_THROW((SensorModel{SensorShape::Circle, 1, false}.validate(Connectivity::Eight)),
               ParameterError);
  EXPECT_NO_THROW((SensorModel{SensorShape::Circle, 1, false}.validate(Connectivity::Four)));
  try {
    SensorModel{SensorShape::Square, 100, false}.validate(Connectivity::Four);
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("[1, 64]"), std::string::npos) << e.what();
  }
  EXPECT_EQ(parseSensorShape("circle"), SensorShape::Circle);
  EXPECT_THROW(parseSensorShape("hexagon"), ParameterError);
}

}  // namespace
}  // namespace scout

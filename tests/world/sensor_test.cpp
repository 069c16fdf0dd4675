#include "scout/world/sensor.hpp"

#include <gtest/gtest.h>

#include <set>

#include "scout/core/error.hpp"
#include "support/ascii_grid.hpp"

namespace scout {
namespace {

std::vector<Cell> visible(const Footprint& fp, const OccupancyGrid& truth, Cell agent) {
  std::vector<Cell> seen;
  const auto blocked = [&truth](Cell c) { return truth(c) == CellState::Occupied; };
  fp.forEachVisible(truth.width(), truth.height(), agent, blocked,
                    [&seen](Cell c) { seen.push_back(c); });
  return seen;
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

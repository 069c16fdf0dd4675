#include "scout/search/passability.hpp"

#include <gtest/gtest.h>

#include "scout/search/astar.hpp"

namespace scout::search {
namespace {

Grid<CellState> beliefWithUnknownGap() {
  // Free column on the left and right, a wall in the middle with one unknown
  // cell in it.
  Grid<CellState> cells(3, 3, CellState::Free);
  cells(Cell{1, 0}) = CellState::Occupied;
  cells(Cell{1, 1}) = CellState::Unknown;
  cells(Cell{1, 2}) = CellState::Occupied;
  return cells;
}

TEST(PassabilityTest, UnknownPolicy) {
  const Grid<CellState> cells = beliefWithUnknownGap();
  const PassabilityGrid free = makePassability(cells, UnknownPolicy::Free);
  const PassabilityGrid blocked = makePassability(cells, UnknownPolicy::Blocked);
  ASSERT_EQ(free.width(), 3);
  ASSERT_EQ(free.height(), 3);
  EXPECT_EQ(free(Cell{0, 0}), 1);
  EXPECT_EQ(free(Cell{1, 0}), 0);
  EXPECT_EQ(free(Cell{1, 1}), 1);
  EXPECT_EQ(blocked(Cell{1, 1}), 0);
  EXPECT_EQ(blocked(Cell{0, 0}), 1);
  EXPECT_EQ(makePassability(cells)(Cell{1, 1}), 1) << "default policy: unknown is free";
}

TEST(PassabilityTest, SearchFollowsThePolicy) {
  const Grid<CellState> cells = beliefWithUnknownGap();
  AStar astar;
  const PathResult through =
      astar.find(makePassability(cells, UnknownPolicy::Free), Cell{0, 1}, Cell{2, 1});
  ASSERT_TRUE(through.found());
  EXPECT_EQ(through.length, 2.0);
  EXPECT_EQ(
      astar.find(makePassability(cells, UnknownPolicy::Blocked), Cell{0, 1}, Cell{2, 1}).status,
      SearchStatus::NoPath);
}

}  // namespace
}  // namespace scout::search

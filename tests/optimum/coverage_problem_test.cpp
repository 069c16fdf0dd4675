#include "scout/optimum/coverage_problem.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "scout/core/error.hpp"
#include "scout/grid/motion.hpp"
#include "scout/world/belief.hpp"
#include "support/ascii_grid.hpp"

namespace scout::optimum {
namespace {

const std::initializer_list<std::string> kRooms{
    "##########",  //
    "#S...#...#",  //
    "#....#...#",  //
    "#........#",  //
    "######.###",  //
    "#........#",  //
    "##########",
};

// The problem's scan sets are what Belief::scan explores (restricted to C).
void expectScansMatchBelief(const SensorModel& sensor, Connectivity connectivity) {
  const OccupancyGrid truth = testing::asciiGrid(kRooms);
  const CoverageProblem problem(truth, testing::findMark(kRooms, 'S'), sensor, connectivity);
  const Footprint footprint(sensor);
  for (std::size_t v = 0; v < problem.vertexCount(); ++v) {
    for (int slot = 0; slot < kHeadings; ++slot) {
      Belief belief(truth.width(), truth.height());
      belief.scan(truth, problem.vertexCell(v), kNeighbourOffsets[static_cast<std::size_t>(slot)],
                  footprint);
      std::vector<Cell> expected;
      for (std::size_t i = 0; i < truth.size(); ++i) {
        if (belief.mask()[i] != 0 && problem.target().coverable[i] != 0) {
          expected.push_back(truth.cell(i));
        }
      }
      std::vector<Cell> got;
      for (const std::uint32_t t : problem.seen(v, slot)) got.push_back(problem.targetCell(t));
      ASSERT_EQ(got, expected) << "vertex " << problem.vertexCell(v) << " slot " << slot;
      for (const std::uint32_t t : problem.seenAlways(v)) {
        EXPECT_TRUE(std::count(got.begin(), got.end(), problem.targetCell(t)) == 1);
      }
    }
  }
}

TEST(CoverageProblem, ScansAreTheBeliefsScans) {
  expectScansMatchBelief(SensorModel(SensorShape::Square, 2), Connectivity::Four);
  expectScansMatchBelief(SensorModel(SensorShape::Circle, 3, true), Connectivity::Eight);
  LaserParams laser;
  laser.range = 5;
  laser.fov = 120;
  laser.beams = 30;
  expectScansMatchBelief(SensorModel(SensorShape::Laser, 3, true, laser), Connectivity::Four);
}

TEST(CoverageProblem, CountsRAndCAsTheEpisodeDoes) {
  const OccupancyGrid truth = testing::asciiGrid(kRooms);
  const Cell start = testing::findMark(kRooms, 'S');
  const CoverageProblem problem(truth, start, SensorModel(SensorShape::Square, 1),
                                Connectivity::Four);
  const CoverageTarget target = coverageTarget(truth, start, Connectivity::Four);
  EXPECT_EQ(problem.vertexCount(), target.reachable_count);
  EXPECT_EQ(problem.targetCount(), target.coverable_count);
  EXPECT_EQ(problem.vertexCell(problem.startVertex()), start);
  EXPECT_TRUE(problem.feasible());
  const std::uint32_t from[] = {problem.startVertex()};
  const std::vector<std::int32_t> dist = problem.stepDistances(from);
  // (1, 1) to (8, 5): through the door at (6, 4).
  EXPECT_EQ(dist[static_cast<std::size_t>(problem.vertexOf(Cell{8, 5}))], 7 + 4);
  std::vector<std::uint32_t> path;
  const std::uint32_t goal[] = {static_cast<std::uint32_t>(problem.vertexOf(Cell{8, 5}))};
  problem.appendShortestPath(problem.startVertex(), problem.stepDistances(goal), path);
  ASSERT_EQ(path.size(), 11u);
  EXPECT_EQ(problem.vertexCell(path.back()), (Cell{8, 5}));
}

TEST(CoverageProblem, RefusesBadParameters) {
  const OccupancyGrid truth = testing::asciiGrid(kRooms);
  try {
    const CoverageProblem p(truth, Cell{1, 1}, SensorModel(SensorShape::Square, 0),
                            Connectivity::Four);
    FAIL() << "radius 0 accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "sensor radius r");
  }
  try {
    const CoverageProblem p(truth, Cell{0, 0}, SensorModel(SensorShape::Square, 1),
                            Connectivity::Four);
    FAIL() << "a start inside an obstacle accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "start");
  }
}

}  // namespace
}  // namespace scout::optimum

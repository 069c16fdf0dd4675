#include "scout/io/map_convert.hpp"

#include <gtest/gtest.h>

#include <set>

#include "io_test_support.hpp"
#include "scout/grid/components.hpp"
#include "scout/grid/resample.hpp"

namespace scout::io {
namespace {

using test::gridFromAscii;
using test::TempDir;

TEST(Coarsen, AnyOccupiedFineCellMakesTheCoarseCellOccupied) {
  const Grid<CellState> fine = gridFromAscii({"....#.",  //
                                              "......",  //
                                              "..?...",  //
                                              "......",  //
                                              "#.....",  //
                                              "......"});
  EXPECT_EQ(coarsen(fine, 1, 2), gridFromAscii({"..#",  //
                                                ".?.",  //
                                                "#.."}));
  // 6 cells of 1 into cells of 4: ceil(6 / 4) = 2, the last one partly outside.
  EXPECT_EQ(coarsen(fine, 1, 4), gridFromAscii({"?#",  //
                                                "#."}));
  // A ratio of 1.5: coarse cell 1 covers fine [1.5, 3), i.e. fine cells 1 and 2.
  EXPECT_EQ(coarsen(fine, 0.1, 0.15), gridFromAscii({"..##",  //
                                                     ".?..",  //
                                                     "#...",  //
                                                     "#..."}));
  EXPECT_EQ(coarsen(fine, 0.05, 0.05), fine);
  EXPECT_THROW(coarsen(fine, 0.1, 0.05), ParameterError);
  EXPECT_THROW(coarsen(fine, 0, 1), ParameterError);
}

// Every free component of the coarse map lies on free fine cells of a single
// fine component: conversion joins nothing that a wall kept apart.
void expectNoLeak(const OccupancyGrid& fine, const OccupancyGrid& coarse, double ratio) {
  const Components f = freeComponents(fine, Connectivity::Four);
  const Components c = freeComponents(coarse, Connectivity::Four);
  std::vector<std::set<std::int32_t>> under(c.count());
  std::size_t free_coarse = 0;
  for (int y = 0; y < coarse.height(); ++y) {
    for (int x = 0; x < coarse.width(); ++x) {
      const std::int32_t id = c.label(Cell{x, y});
      if (id < 0) continue;
      ++free_coarse;
      for (int fy = static_cast<int>(y * ratio); fy < static_cast<int>((y + 1) * ratio); ++fy) {
        for (int fx = static_cast<int>(x * ratio); fx < static_cast<int>((x + 1) * ratio); ++fx) {
          if (!fine.contains(Cell{fx, fy})) continue;
          ASSERT_EQ(fine(Cell{fx, fy}), CellState::Free);
          under[static_cast<std::size_t>(id)].insert(f.label(Cell{fx, fy}));
        }
      }
    }
  }
  EXPECT_GT(free_coarse, 0u);
  for (const auto& ids : under) EXPECT_EQ(ids.size(), 1u);
}

TEST(MapConvert, KeepsEveryWallOfAFloorPlan) {
  TempDir dir;
  const auto plan = test::dataDir() / "houseexpo" / "house_expo_room_1451.json";
  const OccupancyGrid fine = readTruthMap(plan);
  for (const int factor : {2, 3, 4}) {
    SCOPED_TRACE(factor);
    MapConvertParams p;
    p.resolution = 0.1 * factor;
    const MapConvertResult r = convertMap(plan, dir / "plan.yaml", p);
    EXPECT_DOUBLE_EQ(r.source_resolution, 0.1);
    const MapFile back = readMap(dir / "plan.yaml");
    EXPECT_EQ(back.cells, r.cells);
    EXPECT_DOUBLE_EQ(back.ros.resolution, 0.1 * factor);
    expectNoLeak(fine, toTruth(r.cells), factor);
  }
}

TEST(MapConvert, KeepsEveryWallOfARosMap) {
  TempDir dir;
  const auto yaml = test::dataDir() / "rosmaps" / "willow-2010-02-18-0.10.yaml";
  const OccupancyGrid fine = readTruthMap(yaml);
  MapConvertParams p;
  p.resolution = 0.2;
  const MapConvertResult r = convertMap(yaml, dir / "willow.png", p);
  EXPECT_DOUBLE_EQ(r.source_resolution, 0.1);
  EXPECT_EQ(r.cells.width(), (fine.width() + 1) / 2);
  // A plain image keeps occupied cells (unknown grey reads back as free there).
  const Grid<CellState> png = readMap(dir / "willow.png").cells;
  ASSERT_EQ(png.size(), r.cells.size());
  for (std::size_t i = 0; i < png.size(); ++i) {
    EXPECT_EQ(png[i] == CellState::Occupied, r.cells[i] == CellState::Occupied);
  }
  expectNoLeak(fine, toTruth(r.cells), 2);
  // The origin moves so that the top-left corner stays put.
  const MapFile in = readMap(yaml);
  const MapConvertResult y = convertMap(yaml, dir / "willow.yaml", p);
  const MapFile out = readMap(dir / "willow.yaml");
  EXPECT_EQ(out.cells, y.cells);
  EXPECT_NEAR(out.ros.origin[1] + y.cells.height() * 0.2,
              in.ros.origin[1] + in.cells.height() * 0.1, 1e-6);
}

TEST(MapConvert, ImagesTakeOneUnitPerCellUnlessTold) {
  TempDir dir;
  writeMap(dir / "m.map", gridFromAscii({"#...", "....", "....", "...#"}));
  MapConvertParams p;
  p.resolution = 2;
  EXPECT_EQ(convertMap(dir / "m.map", dir / "c.map", p).cells, gridFromAscii({"#.", ".#"}));
  p.source_resolution = 0.5;
  p.resolution = 1;
  EXPECT_EQ(convertMap(dir / "m.map", dir / "c.map", p).cells, gridFromAscii({"#.", ".#"}));
  p.resolution = 0.25;
  EXPECT_THROW(convertMap(dir / "m.map", dir / "c.map", p), ParameterError);
}

}  // namespace
}  // namespace scout::io

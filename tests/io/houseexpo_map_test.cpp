#include "scout/io/houseexpo_map.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io_test_support.hpp"
#include "scout/grid/components.hpp"

namespace scout::io {
namespace {

using test::gridFromAscii;
using test::TempDir;

struct P {
  double x, y;
};

std::string planJson(const std::vector<P>& verts) {
  nlohmann::json j;
  j["verts"] = nlohmann::json::array();
  for (const P p : verts) j["verts"].push_back({p.x, p.y});
  j["id"] = "test";
  return j.dump();
}

MapFile readPlan(const TempDir& dir, const std::string& text, double resolution = 0.1) {
  const auto path = dir / "plan.json";
  test::writeBytes(path, text);
  return readHouseExpoMap(path, HouseExpoParams{resolution});
}

std::size_t countFree(const Grid<CellState>& g) {
  return static_cast<std::size_t>(std::count(g.begin(), g.end(), CellState::Free));
}

// Independent check of the wall rule: the segment between the centres (in
// metres) of two 4-adjacent free cells meets no edge of the polygon.
double cross(P a, P b, P c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }
bool meets(P a, P b, P c, P d) {
  const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  const auto on = [](P p, P q, P r) {
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  return (d1 == 0 && on(a, b, c)) || (d2 == 0 && on(a, b, d)) || (d3 == 0 && on(c, d, a)) ||
         (d4 == 0 && on(c, d, b));
}

// Counts adjacent free pairs whose centre segment crosses an edge (0 = no gap).
int leaks(const MapFile& map, const std::vector<P>& verts) {
  const auto& g = map.cells;
  const double r = map.ros.resolution;
  const auto centre = [&](Cell c) {
    return P{map.ros.origin[0] + (c.x + 0.5) * r,
             map.ros.origin[1] + (g.height() - 1 - c.y + 0.5) * r};
  };
  int n = 0;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      for (const Cell d : {Cell{1, 0}, Cell{0, 1}}) {
        const Cell a{x, y};
        const Cell b = a + d;
        if (!g.contains(b) || g(a) != CellState::Free || g(b) != CellState::Free) continue;
        for (std::size_t i = 0; i < verts.size(); ++i) {
          if (meets(centre(a), centre(b), verts[i], verts[(i + 1) % verts.size()])) ++n;
        }
      }
    }
  }
  return n;
}

TEST(HouseExpoMap, RectangleOnTheGridKeepsItsArea) {
  TempDir dir;
  // 0.9 m x 0.5 m at 0.1 m per cell: 9 x 5 = 45 free cells, the edges on cell
  // boundaries; one occupied cell on the left and bottom, x0 = y0 = 0.
  const MapFile m = readPlan(dir, planJson({{0.1, 0.1}, {1.0, 0.1}, {1.0, 0.6}, {0.1, 0.6}}));
  EXPECT_EQ(m.cells.width(), 12);
  EXPECT_EQ(m.cells.height(), 8);
  EXPECT_EQ(countFree(m.cells), 45u);
  EXPECT_DOUBLE_EQ(m.ros.resolution, 0.1);
  EXPECT_DOUBLE_EQ(m.ros.origin[0], 0.0);
  EXPECT_DOUBLE_EQ(m.ros.origin[1], 0.0);
  // At 0.2 m the 1.0 m side lands on a boundary, 0.1 m and 0.6 m do not:
  // columns 0.2 .. 1.0 (4), rows 0.2 .. 0.6 (2) are free and untouched.
  EXPECT_EQ(
      countFree(
          readPlan(dir, planJson({{0.1, 0.1}, {1.0, 0.1}, {1.0, 0.6}, {0.1, 0.6}}), 0.2).cells),
      8u);
}

TEST(HouseExpoMap, LShapeCellForCell) {
  TempDir dir;
  // Area 0.5 x 0.2 + 0.2 x 0.3 = 0.16 m^2 = 16 cells; row 0 is the top (y up).
  const MapFile m = readPlan(
      dir, planJson({{0.1, 0.1}, {0.6, 0.1}, {0.6, 0.3}, {0.3, 0.3}, {0.3, 0.6}, {0.1, 0.6}}));
  EXPECT_EQ(m.cells, gridFromAscii({"########",  // y 0.7 .. 0.8
                                    "########",  //
                                    "#..#####",  // y 0.5 .. 0.6
                                    "#..#####",  //
                                    "#..#####",  //
                                    "#.....##",  //
                                    "#.....##",  // y 0.1 .. 0.2
                                    "########"}));
  EXPECT_EQ(leaks(m, {{0.1, 0.1}, {0.6, 0.1}, {0.6, 0.3}, {0.3, 0.3}, {0.3, 0.6}, {0.1, 0.6}}), 0);
}

TEST(HouseExpoMap, DiagonalEdgeIsAClosedWall) {
  TempDir dir;
  // Right triangle with legs 0.8 m: the hypotenuse x + y = 10 (cells) passes
  // through the interiors of the cells with i + j = 9, which are occupied.
  // Free: i, j >= 1 and i + j <= 8, i.e. 7 + 6 + ... + 1 = 28 cells.
  const std::vector<P> verts{{0.1, 0.1}, {0.9, 0.1}, {0.1, 0.9}};
  const MapFile m = readPlan(dir, planJson(verts));
  EXPECT_EQ(countFree(m.cells), 28u);
  EXPECT_EQ(leaks(m, verts), 0);
  // Off the grid, at 0.07 m, the wall still has no gap.
  EXPECT_EQ(leaks(readPlan(dir, planJson(verts), 0.07), verts), 0);
}

TEST(HouseExpoMap, NotchIsAtLeastOneCell) {
  TempDir dir;
  // A 0.05 m wide notch 0.3 m deep into a 1 m square: thinner than a cell,
  // still a wall of at least one cell with no free pair across it.
  const std::vector<P> verts{{0.1, 0.1},  {1.1, 0.1},  {1.1, 0.53}, {0.8, 0.53},
                             {0.8, 0.58}, {1.1, 0.58}, {1.1, 1.1},  {0.1, 1.1}};
  const MapFile m = readPlan(dir, planJson(verts));
  EXPECT_EQ(leaks(m, verts), 0);
  EXPECT_EQ(m.cells(Cell{9, 7}), CellState::Occupied);  // x 0.9 .. 1.0, y 0.5 .. 0.6 (row 12 - 5)
}

TEST(HouseExpoMap, ShippedPlansHaveNoGapsAndOneRegion) {
  for (const char* name :
       {"1f99717550c31ae321ca2313edceedcc.json", "3a977bda0c177c31c8c64e8076562d5a.json",
        "75555d2f4a69546c4c811f85bac572d9.json", "house_expo_room_0000.json",
        "house_expo_room_1451.json"}) {
    SCOPED_TRACE(name);
    const auto path = test::dataDir() / "houseexpo" / name;
    const MapFile m = readMap(path);
    const nlohmann::json j = nlohmann::json::parse(test::readBytes(path));
    std::vector<P> verts;
    for (const auto& v : j["verts"]) verts.push_back({v[0].get<double>(), v[1].get<double>()});
    EXPECT_EQ(leaks(m, verts), 0);
    // Free area close to the shoelace area (STATS.txt) less a border strip.
    double area = 0;
    for (std::size_t i = 0; i < verts.size(); ++i) {
      const P a = verts[i];
      const P b = verts[(i + 1) % verts.size()];
      area += a.x * b.y - b.x * a.y;
    }
    area = std::abs(area) / 2;
    const double free_area = static_cast<double>(countFree(m.cells)) * 0.01;
    EXPECT_LE(free_area, area);
    EXPECT_GT(free_area, 0.75 * area);
  }
}

std::string errorOf(const TempDir& dir, const std::string& text) {
  try {
    readPlan(dir, text);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(HouseExpoMap, RejectsMalformedFilesNamingFileAndKey) {
  TempDir dir;
  const std::string file = (dir / "plan.json").string();
  const auto expect = [&](const std::string& text, const std::string& key) {
    const std::string message = errorOf(dir, text);
    SCOPED_TRACE(text);
    EXPECT_NE(message.find(file), std::string::npos) << message;
    EXPECT_NE(message.find(key), std::string::npos) << message;
  };
  expect(R"({"id": "x"})", "'verts'");
  expect(R"({"verts": 3})", "'verts'");
  expect(R"({"verts": [[0, 0], [1, 0]]})", "'verts'");
  expect(R"({"verts": [[0, 0], [1, 0], [0, 0]]})", "at least 3 distinct");
  expect(R"({"verts": [[0, 0], [1, 0], [1, "a"]]})", "'verts[2]'");
  expect(R"({"verts": [[0, 0], [1, 0], [1]]})", "'verts[2]'");
  expect(R"({"verts": [[0, 0], [1, 1], [1, 0], [0, 1]]})", "intersects itself");
  expect(R"({"verts": [[0, 0], [2, 0], [1, 0], [1, 1]]})", "intersects itself");
  expect(R"({"verts": [[0, 0], [1e6, 0], [1e6, 1e6], [0, 1e6]]})", "cells a side");
  expect(R"({"verts": [[0, 0], [1, 0], [1, 1]], "bbox": {"min": [0, 0]}})", "'bbox'");
  expect(R"({"verts": [[0, 0], [1, 0], [1, 1]], "bbox": {"min": [0, 0], "max": [0.5, 1]}})",
         "'bbox'");
  expect(R"({"verts": [[0, 0], [1, 0], [1, 1]], "room_category": 3})", "'room_category'");
  expect(R"({"verts": [[0, 0], )", "not valid JSON");
  // A number beyond a double's range (found by fuzz_houseexpo: it escaped as
  // nlohmann's out_of_range and terminated the process).
  expect(R"({"verts": [[0, 0], [3e992, 0], [1, 1]]})", "not valid JSON");
  expect(R"([1, 2])", "JSON object");
  EXPECT_THROW(readPlan(dir, planJson({{0, 0}, {1, 0}, {1, 1}}), 0), ParameterError);
}

TEST(HouseExpoMap, ReadMapDispatchesJsonAtAResolution) {
  TempDir dir;
  test::writeBytes(dir / "p.JSON", planJson({{0.1, 0.1}, {1.0, 0.1}, {1.0, 0.6}, {0.1, 0.6}}));
  EXPECT_EQ(countFree(readMap(dir / "p.JSON").cells), 45u);
  EXPECT_EQ(countFree(readTruthMap(dir / "p.JSON", MapReadOptions{0.05})), 180u);
  EXPECT_TRUE(isReadableMapFile(dir / "p.JSON"));
  EXPECT_THROW(writeMap(dir / "out.json", readMap(dir / "p.JSON").cells), ParameterError);
}

}  // namespace
}  // namespace scout::io

#include "scout/grid/floorplan_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "scout/core/error.hpp"
#include "scout/grid/components.hpp"
#include "scout/grid/map_generator.hpp"
#include "support/ascii_grid.hpp"

namespace scout {
namespace {

using testing::countState;

FloorplanParams sized(int width, int height) {
  FloorplanParams p;
  p.width = width;
  p.height = height;
  return p;
}

bool inside(const FloorplanRect& r, Cell c) {
  return c.x >= r.x0 && c.x <= r.x1 && c.y >= r.y0 && c.y <= r.y1;
}

// Connected, closed by the border, and at least a quarter free.
void expectWellFormed(const OccupancyGrid& g, const std::string& what) {
  EXPECT_EQ(freeComponents(g).count(), 1u) << what;
  for (int x = 0; x < g.width(); ++x) {
    EXPECT_EQ(g(Cell{x, 0}), CellState::Occupied) << what;
    EXPECT_EQ(g(Cell{x, g.height() - 1}), CellState::Occupied) << what;
  }
  for (int y = 0; y < g.height(); ++y) {
    EXPECT_EQ(g(Cell{0, y}), CellState::Occupied) << what;
    EXPECT_EQ(g(Cell{g.width() - 1, y}), CellState::Occupied) << what;
  }
  EXPECT_GE(static_cast<double>(countState(g, CellState::Free)),
            0.25 * static_cast<double>(g.size()))
      << what;
}

// The longest run of occupied cells along the four sides of the bounding box
// of the free cells. A rectangular building has runs of one (the walls that
// meet the outline); a notch leaves a run as long as the rooms it cut away.
int longestOutlineRun(const OccupancyGrid& g) {
  int x0 = g.width();
  int y0 = g.height();
  int x1 = -1;
  int y1 = -1;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (g(Cell{x, y}) != CellState::Free) continue;
      x0 = std::min(x0, x);
      y0 = std::min(y0, y);
      x1 = std::max(x1, x);
      y1 = std::max(y1, y);
    }
  }
  int best = 0;
  const auto line = [&](Cell from, Cell step, int n) {
    int run = 0;
    for (int i = 0; i < n; ++i) {
      const Cell c{from.x + i * step.x, from.y + i * step.y};
      run = g(c) == CellState::Occupied ? run + 1 : 0;
      best = std::max(best, run);
    }
  };
  line({x0, y0}, {1, 0}, x1 - x0 + 1);
  line({x0, y1}, {1, 0}, x1 - x0 + 1);
  line({x0, y0}, {0, 1}, y1 - y0 + 1);
  line({x1, y0}, {0, 1}, y1 - y0 + 1);
  return best;
}

TEST(Floorplan, ConnectedClosedAndMostlyFreeOnManySeedsAndSizes) {
  const std::vector<std::pair<int, int>> sizes{{50, 50},  {64, 48},  {73, 91},   {100, 100},
                                               {150, 60}, {60, 150}, {200, 200}, {200, 50}};
  for (const auto& [w, h] : sizes) {
    for (std::uint64_t seed = 0; seed < 25; ++seed) {
      expectWellFormed(
          generateFloorplan(sized(w, h), seed),
          std::to_string(w) + " x " + std::to_string(h) + " seed " + std::to_string(seed));
    }
  }
}

TEST(Floorplan, WellFormedAcrossParameters) {
  std::vector<FloorplanParams> variants;
  FloorplanParams p;
  p.corridor_width = 1;
  p.door_width = 1;
  variants.push_back(p);
  p = {};
  p.corridor_width = 5;
  p.min_room_size = 6;
  p.max_room_size = 20;
  p.door_width = 4;
  variants.push_back(p);
  p = {};
  p.min_room_size = 2;
  p.max_room_size = 5;
  p.furniture = 0.3;
  variants.push_back(p);
  p = {};
  p.notches = 16;
  p.notch_size = 0.5;
  p.furniture = 0.3;
  variants.push_back(p);
  p = {};
  p.notches = 0;
  p.corridor_width = 64;  // wider than any part: rooms only, joined room to room
  variants.push_back(p);
  for (std::size_t v = 0; v < variants.size(); ++v) {
    for (int size : {50, 80, 120, 200}) {
      for (std::uint64_t seed = 0; seed < 8; ++seed) {
        FloorplanParams q = variants[v];
        q.width = size;
        q.height = size;
        expectWellFormed(generateFloorplan(q, seed), "variant " + std::to_string(v) + " size " +
                                                         std::to_string(size) + " seed " +
                                                         std::to_string(seed));
      }
    }
  }
}

TEST(Floorplan, TinyMapsAreWellFormed) {
  for (int size = 8; size <= 20; ++size) {
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      expectWellFormed(generateFloorplan(sized(size, size + 3), seed),
                       "size " + std::to_string(size) + " seed " + std::to_string(seed));
    }
  }
}

// Closing the doors leaves every room a component of its own: a room is
// entered only through its doors.
TEST(Floorplan, RoomsAreEnteredOnlyThroughDoors) {
  for (int size : {50, 100, 200}) {
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      const std::string what = "size " + std::to_string(size) + " seed " + std::to_string(seed);
      const FloorplanLayout plan = generateFloorplanLayout(sized(size, size), seed);
      ASSERT_GE(plan.rooms.size(), 4u) << what;
      ASSERT_FALSE(plan.corridors.empty()) << what;
      ASSERT_FALSE(plan.doors.empty()) << what;
      // Region of every cell: rooms 0.., corridors -2, elsewhere -1.
      Grid<int> region(size, size, -1);
      for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
        const FloorplanRect& r = plan.rooms[i];
        for (int y = r.y0; y <= r.y1; ++y) {
          for (int x = r.x0; x <= r.x1; ++x) region(Cell{x, y}) = static_cast<int>(i);
        }
      }
      for (const FloorplanRect& r : plan.corridors) {
        for (int y = r.y0; y <= r.y1; ++y) {
          for (int x = r.x0; x <= r.x1; ++x) {
            EXPECT_EQ(plan.grid(Cell{x, y}), CellState::Free) << what;
            region(Cell{x, y}) = -2;
          }
        }
      }
      std::vector<int> doors_of(plan.rooms.size(), 0);
      OccupancyGrid closed = plan.grid;
      for (Cell d : plan.doors) {
        EXPECT_EQ(plan.grid(d), CellState::Free) << what;
        EXPECT_EQ(region(d), -1) << what << ": a door inside a room or corridor at " << d;
        closed(d) = CellState::Occupied;
        for (Cell step : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
          const int r = region(d + step);
          if (r >= 0) ++doors_of[static_cast<std::size_t>(r)];
        }
      }
      for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
        EXPECT_GT(doors_of[i], 0) << what << ": room " << i << " has no door";
      }
      // Every free cell outside rooms and corridors is a door.
      for (std::size_t i = 0; i < closed.size(); ++i) {
        EXPECT_TRUE(closed[i] != CellState::Free || region[i] != -1) << what;
      }
      const Components parts = freeComponents(closed);
      std::vector<std::set<int>> regions_of(parts.count());
      for (std::size_t i = 0; i < closed.size(); ++i) {
        if (parts.label[i] >= 0)
          regions_of[static_cast<std::size_t>(parts.label[i])].insert(region[i]);
      }
      for (const std::set<int>& regions : regions_of) {
        EXPECT_EQ(regions.size(), 1u)
            << what << ": a component spans " << regions.size() << " regions";
      }
      // One component per room, and the corridors.
      EXPECT_GE(parts.count(), plan.rooms.size() + 1) << what;
      EXPECT_EQ(freeComponents(plan.grid).count(), 1u) << what;
    }
  }
}

TEST(Floorplan, RoomSidesWithinBoundsAndVaried) {
  FloorplanParams p = sized(120, 90);
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const FloorplanLayout plan = generateFloorplanLayout(p, seed);
    std::set<int> areas;
    for (const FloorplanRect& r : plan.rooms) {
      const int w = r.x1 - r.x0 + 1;
      const int h = r.y1 - r.y0 + 1;
      EXPECT_GE(std::min(w, h), p.min_room_size);
      EXPECT_LE(std::max(w, h), p.max_room_size);
      areas.insert(w * h);
    }
    EXPECT_GT(areas.size(), 5u);
  }
}

TEST(Floorplan, FurnitureCoversItsShareAndNeverBlocksADoor) {
  FloorplanParams p = sized(100, 100);
  p.furniture = 0.2;
  double covered = 0;
  double floor = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const FloorplanLayout plan = generateFloorplanLayout(p, seed);
    for (const FloorplanRect& r : plan.rooms) {
      for (int y = r.y0; y <= r.y1; ++y) {
        for (int x = r.x0; x <= r.x1; ++x) {
          covered += plan.grid(Cell{x, y}) == CellState::Occupied ? 1 : 0;
          floor += 1;
        }
      }
    }
    for (Cell d : plan.doors) {
      for (Cell step : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
        EXPECT_TRUE(plan.grid(d + step) == CellState::Free ||
                    std::none_of(plan.rooms.begin(), plan.rooms.end(),
                                 [&](const FloorplanRect& r) { return inside(r, d + step); }))
            << "furniture in front of the door at " << d;
      }
    }
  }
  EXPECT_GT(covered / floor, 0.15);
  EXPECT_LT(covered / floor, 0.25);
  p.furniture = 0;
  const FloorplanLayout bare = generateFloorplanLayout(p, 3);
  for (const FloorplanRect& r : bare.rooms) {
    for (int y = r.y0; y <= r.y1; ++y) {
      for (int x = r.x0; x <= r.x1; ++x) EXPECT_EQ(bare.grid(Cell{x, y}), CellState::Free);
    }
  }
}

TEST(Floorplan, OutlineIsIrregular) {
  for (int size : {50, 100, 200}) {
    FloorplanParams p = sized(size, size);
    p.furniture = 0;
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      const OccupancyGrid g = generateFloorplan(p, seed);
      EXPECT_GE(longestOutlineRun(g), 3) << "size " << size << " seed " << seed;
    }
    // Without notches the building is the whole rectangle inside the border.
    p.notches = 0;
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      const OccupancyGrid g = generateFloorplan(p, seed);
      EXPECT_EQ(longestOutlineRun(g), 1) << "size " << size << " seed " << seed;
      EXPECT_EQ(g(Cell{1, 1}), CellState::Free);
      EXPECT_EQ(g(Cell{size - 2, size - 2}), CellState::Free);
    }
  }
}

TEST(Floorplan, SameSeedSameMapDifferentSeedDifferentMap) {
  const FloorplanParams p = sized(80, 60);
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    EXPECT_EQ(generateFloorplan(p, seed), generateFloorplan(p, seed));
    EXPECT_FALSE(generateFloorplan(p, seed) == generateFloorplan(p, seed + 1));
  }
  const FloorplanLayout a = generateFloorplanLayout(p, 9);
  const FloorplanLayout b = generateFloorplanLayout(p, 9);
  EXPECT_EQ(a.doors.size(), b.doors.size());
  EXPECT_EQ(a.rooms.size(), b.rooms.size());
  EXPECT_EQ(a.grid, b.grid);
}

// Pins the exact output, so that a change of algorithm or platform that alters
// the maps is caught (the parameters are explicit, so new defaults do not move it).
TEST(Floorplan, PinnedOutput) {
  FloorplanParams p;
  p.width = 60;
  p.height = 45;
  p.corridor_width = 2;
  p.min_room_size = 4;
  p.max_room_size = 12;
  p.door_width = 2;
  p.notches = 2;
  p.notch_size = 0.35;
  p.furniture = 0.05;
  const OccupancyGrid g = generateFloorplan(p, 1);
  std::uint64_t hash = 14695981039346656037ULL;  // FNV-1a
  for (CellState s : g) {
    hash ^= static_cast<std::uint8_t>(s);
    hash *= 1099511628211ULL;
  }
  EXPECT_EQ(countState(g, CellState::Occupied), 1054u);
  EXPECT_EQ(hash, 7161769445954439227ULL);
}

TEST(Floorplan, RegisteredByName) {
  const std::vector<std::string> names = mapGeneratorNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "floorplan"), names.end());
  MapGeneratorParams params = defaultMapGeneratorParams("floorplan");
  ASSERT_TRUE(std::holds_alternative<FloorplanParams>(params));
  EXPECT_EQ(mapGeneratorName(params), "floorplan");
  auto& p = std::get<FloorplanParams>(params);
  p.width = 70;
  p.height = 40;
  EXPECT_EQ(generateMap(params, 4), generateFloorplan(p, 4));
}

TEST(Floorplan, RejectsBadParametersByName) {
  const auto expectNamed = [](const FloorplanParams& p, const std::string& name,
                              const std::string& range) {
    try {
      p.validate();
      FAIL() << "expected ParameterError for " << name;
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.name(), name);
      EXPECT_NE(std::string(e.what()).find(range), std::string::npos) << e.what();
    }
    EXPECT_THROW(generateFloorplan(p, 1), ParameterError);
  };
  FloorplanParams p;
  EXPECT_NO_THROW(p.validate());
  p.width = 7;
  expectNamed(p, "width", "[8, 16384]");
  p = {};
  p.height = 16385;
  expectNamed(p, "height", "[8, 16384]");
  p = {};
  p.corridor_width = 0;
  expectNamed(p, "corridor_width", "[1, 64]");
  p = {};
  p.min_room_size = 1;
  expectNamed(p, "min_room_size", "[2, 1024]");
  p = {};
  p.max_room_size = 2 * p.min_room_size;
  expectNamed(p, "max_room_size", "[9, 4096]");
  p = {};
  p.door_width = p.min_room_size + 1;
  expectNamed(p, "door_width", "[1, 4]");
  p = {};
  p.notches = 17;
  expectNamed(p, "notches", "[0, 16]");
  p = {};
  p.notch_size = 0.05;
  expectNamed(p, "notch_size", "[0.1, 0.5]");
  p = {};
  p.furniture = -0.1;
  expectNamed(p, "furniture", "[0, 0.3]");
}

}  // namespace
}  // namespace scout

#pragma once
/// Structured maps: the floor of an office building. An irregular outline (a
/// rectangle with rooms cut away at its corners and sides), corridors cut
/// through it, rooms split off each side of them by one-cell walls, each room
/// joined by a door to a corridor or to a neighbouring room, and optional
/// furniture (small occupied blocks) in the rooms.

#include <cstdint>
#include <vector>

#include "scout/grid/grid.hpp"

namespace scout {

/// Parameters of the floor-plan generator. A spine corridor runs along the
/// building's longer side; more corridors split the parts recursively while a
/// part is longer than two rooms of max_room_size and a corridor; the parts
/// left are split into rooms as the `rooms` generator splits its building.
/// Then `notches` notches cut away rooms (never a corridor) at a corner or a
/// side of the outline, each up to notch_size of the map's width and height,
/// while at least 30 % of the map stays free.
struct FloorplanParams {
  int width = 50;          ///< [cells], 8 .. 16384
  int height = 50;         ///< [cells], 8 .. 16384
  int corridor_width = 2;  ///< [cells], 1 .. 64
  int min_room_size = 4;   ///< smallest room side, walls excluded [cells], 2 .. 1024
  int max_room_size = 12;  ///< rooms larger than this are split [cells], 2*min_room_size+1 .. 4096
  int door_width = 2;      ///< [cells], 1 .. min_room_size
  int notches = 2;         ///< notches cut into the outline, 0 (a rectangle) .. 16
  double notch_size = 0.35;  ///< largest notch side as a fraction of the map side, 0.1 .. 0.5
  /// Expected fraction of each room's floor covered by furniture, 0 (none) .. 0.3.
  /// Blocks of 1 .. 3 cells a side, never in front of a door and never cutting
  /// a room in two.
  double furniture = 0.05;
  /// Throws ParameterError naming the first bad parameter and its allowed range.
  void validate() const;
};

/// An axis-aligned rectangle of cells, bounds inclusive [cells].
struct FloorplanRect {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
};

/// A floor plan with the layout it was built from.
struct FloorplanLayout {
  OccupancyGrid grid;
  std::vector<FloorplanRect> rooms;      ///< room interiors (furniture included)
  std::vector<FloorplanRect> corridors;  ///< corridor cells
  std::vector<Cell> doors;               ///< wall cells opened as doors
};

/// Generates a floor plan and its layout. All free cells form one 4-connected
/// component, the grid's border is occupied, and closing the doors leaves
/// every room a component of its own.
FloorplanLayout generateFloorplanLayout(const FloorplanParams& params, std::uint64_t seed);

/// Generates a floor plan: generateFloorplanLayout(params, seed).grid.
OccupancyGrid generateFloorplan(const FloorplanParams& params, std::uint64_t seed);

}  // namespace scout

#pragma once
/// Structured maps: a building of rooms, split recursively by one-cell walls with
/// a door in each wall, inside a border wall (binary space partitioning).

#include <cstdint>

#include "scout/grid/grid.hpp"

namespace scout {

struct RoomsParams {
  int width = 50;          ///< [cells], 8 .. 16384
  int height = 50;         ///< [cells], 8 .. 16384
  int min_room_size = 5;   ///< smallest room side, walls excluded [cells], 2 .. 1024
  int max_room_size = 14;  ///< rooms larger than this are split [cells], 2*min_room_size+1 .. 4096
  int door_width = 2;      ///< [cells], 1 .. min_room_size
  /// Throws ParameterError naming the first bad parameter and its allowed range.
  void validate() const;
};

/// Generates a building. All free cells form one 4-connected component.
OccupancyGrid generateRooms(const RoomsParams& params, std::uint64_t seed);

}  // namespace scout

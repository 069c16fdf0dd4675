#pragma once
/// `scout map convert`: read any map, resample it to coarser cells, write it.

#include <filesystem>

#include "scout/io/map_file.hpp"

namespace scout::io {

struct MapConvertParams {
  /// Cell size of the output [m / cell for ROS and HouseExpo maps, else the
  /// input's cell units]; > 0 and >= the source resolution.
  double resolution = 0;
  /// Cell size of the input in the same unit; 0 = from the file: the YAML's
  /// `resolution` for ROS maps, `read.resolution` for HouseExpo plans, and 1
  /// (one unit per cell) for .map files and plain images.
  double source_resolution = 0;
  MapReadOptions read;  ///< HouseExpo plans are rasterised at read.resolution first
  void validate() const;
};

struct MapConvertResult {
  int width = 0;                 ///< of the input [cells]
  int height = 0;                ///< of the input [cells]
  double source_resolution = 0;  ///< the one used
  Grid<CellState> cells;         ///< what was written
};

/// Reads `in` (readMap), coarsens it (scout::coarsen: a coarse cell is Occupied
/// if any fine cell under it is) and writes `out` (writeMap, any writable
/// format). The output's ROS metadata has the new resolution and the origin
/// moved so that the map's top-left corner stays where it was (the coarse grid
/// is tiled from the top-left, so its bottom row may reach below the input's).
MapConvertResult convertMap(const std::filesystem::path& in, const std::filesystem::path& out,
                            const MapConvertParams& params);

}  // namespace scout::io

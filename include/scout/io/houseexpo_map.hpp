#pragma once
/// HouseExpo floor plans (JSON): one simple polygon `verts` [m] bounding the
/// free space, rasterised at a chosen resolution.

#include <filesystem>

#include "scout/io/map_file.hpp"

namespace scout::io {

/// Cell size of a rasterised floor plan [m / cell]: HouseExpo's own 0.1 m by
/// default, 0.005 .. 10.
struct HouseExpoParams {
  double resolution = 0.1;  ///< [m / cell]
  void validate() const;
};

/// Reads a HouseExpo JSON file and rasterises it.
///
/// Cells: column x covers [x0 + x r, x0 + (x + 1) r) in metres (r the
/// resolution) and row y, counted from the bottom, [y0 + y' r, y0 + (y' + 1) r)
/// with y' = height - 1 - y: row 0 is the top (largest y), as in ROS maps, so
/// the grid is HouseExpo's own image upside down. x0 = (floor(min x / r) - 1) r
/// and likewise y0, so that one occupied cell surrounds the plan. A cell is
/// Free when its centre is inside the polygon and no edge passes through its
/// interior; every other cell is Occupied. So a wall (an edge, or one of
/// HouseExpo's 0.1 m notches) is at least one cell thick, and no two
/// 4-adjacent free cells lie on different sides of an edge (the segment
/// between their centres never meets one). An edge lying on a cell boundary
/// takes no free cell away.
///
/// `bbox` and `room_category` are optional; when present they must be
/// well-formed (bbox {"min": [x, y], "max": [x, y]} containing every vertex).
/// Throws ParseError naming the file and the key for a file that is not JSON,
/// a missing or non-array `verts`, a non-numeric or non-finite coordinate,
/// fewer than 3 distinct vertices, a self-intersecting polygon (two edges that
/// are not neighbours meet, or neighbours that overlap), more than 20000
/// vertices, and extents beyond 65536 cells a side or 2^28 cells. The returned
/// `ros` metadata has the resolution and origin {x0, y0, 0} (the lower-left
/// corner, as ROS defines it).
MapFile readHouseExpoMap(const std::filesystem::path& path, const HouseExpoParams& params = {});

}  // namespace scout::io

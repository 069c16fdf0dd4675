#pragma once
/// The true map of a run, as `scout run` and `scout optimum` take it: a map
/// file (with its read options) or a generated map (a MapRequest and a seed),
/// with what a summary says about where it came from.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "scout/grid/cell.hpp"
#include "scout/grid/grid.hpp"
#include "scout/io/map_file.hpp"
#include "scout/run/map_request.hpp"

namespace scout::run {

struct RunMap {
  OccupancyGrid truth;
  /// The file and its read options, or the generator's parameters.
  nlohmann::ordered_json description;
  double resolution = 0;       ///< [m / cell] of a ROS or HouseExpo map, 0 when it has none
  std::optional<Cell> marked;  ///< the start the file marks (DungeonMaps' robot), if any
};

/// Reads `file` when it is not empty, else generates `request` with `seed`.
/// Errors are those of the reader (naming the file) and of the generator
/// (naming the parameter).
RunMap loadRunMap(const std::filesystem::path& file, const io::MapReadOptions& read,
                  const MapRequest& request, std::uint64_t seed);

}  // namespace scout::run

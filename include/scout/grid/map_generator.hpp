#pragma once
/// One entry point to every map generator, chosen by name, so the CLI and
/// experiment configs can name a generator and its parameters as data.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "scout/grid/floorplan_generator.hpp"
#include "scout/grid/maze_generator.hpp"
#include "scout/grid/random_rectangles.hpp"
#include "scout/grid/rooms_generator.hpp"

namespace scout {

using MapGeneratorParams =
    std::variant<RandomRectanglesParams, RoomsParams, MazeParams, FloorplanParams>;

/// Generator names: "rectangles" (the paper's), "rooms", "maze", "floorplan".
std::vector<std::string> mapGeneratorNames();
/// Default parameters of the named generator; throws ParameterError for an
/// unknown name.
MapGeneratorParams defaultMapGeneratorParams(const std::string& name);
/// Name of the generator a parameter set belongs to.
std::string mapGeneratorName(const MapGeneratorParams& params);
/// Validates and generates.
OccupancyGrid generateMap(const MapGeneratorParams& params, std::uint64_t seed);

}  // namespace scout

#include "scout/grid/map_generator.hpp"

#include "scout/core/error.hpp"

namespace scout {

std::vector<std::string> mapGeneratorNames() {
  return {"rectangles", "rooms", "maze", "floorplan"};
}

MapGeneratorParams defaultMapGeneratorParams(const std::string& name) {
  if (name == "rectangles") return RandomRectanglesParams{};
  if (name == "rooms") return RoomsParams{};
  if (name == "maze") return MazeParams{};
  if (name == "floorplan") return FloorplanParams{};
  throw ParameterError("generator", name, "one of: rectangles, rooms, maze, floorplan");
}

std::string mapGeneratorName(const MapGeneratorParams& params) {
  struct Name {
    std::string operator()(const RandomRectanglesParams&) const { return "rectangles"; }
    std::string operator()(const RoomsParams&) const { return "rooms"; }
    std::string operator()(const MazeParams&) const { return "maze"; }
    std::string operator()(const FloorplanParams&) const { return "floorplan"; }
  };
  return std::visit(Name{}, params);
}

OccupancyGrid generateMap(const MapGeneratorParams& params, std::uint64_t seed) {
  struct Generate {
    std::uint64_t seed;
    OccupancyGrid operator()(const RandomRectanglesParams& p) const {
      return generateRandomRectangles(p, seed);
    }
    OccupancyGrid operator()(const RoomsParams& p) const { return generateRooms(p, seed); }
    OccupancyGrid operator()(const MazeParams& p) const { return generateMaze(p, seed); }
    OccupancyGrid operator()(const FloorplanParams& p) const { return generateFloorplan(p, seed); }
  };
  return std::visit(Generate{seed}, params);
}

}  // namespace scout

#include "map_options.hpp"

#include <sstream>

#include "scout/core/error.hpp"

namespace scout::cli {

void addMapOptions(CLI::App& cmd, MapOptions& o) {
  cmd.add_option("--generator", o.generator,
                 "Map generator: rectangles (the paper's), rooms, maze, floorplan")
      ->capture_default_str();
  cmd.add_option("--size", o.size, "Side L of a generated L x L map [cells]")
      ->capture_default_str();
  cmd.add_option("--width", o.width, "Width of a generated map [cells] (overrides --size)");
  cmd.add_option("--height", o.height, "Height of a generated map [cells] (overrides --size)");
  cmd.add_option("--density", o.density, "rectangles: fixed occupied fraction rho");
  cmd.add_option("--density-min", o.density_min, "rectangles: lowest density of the drawn range");
  cmd.add_option("--density-max", o.density_max, "rectangles: highest density of the drawn range");
  cmd.add_option("--max-obstacle", o.max_obstacle_size, "rectangles: largest side s_max [cells]")
      ->capture_default_str();
  cmd.add_option("--min-room", o.rooms.min_room_size, "rooms: smallest room side [cells]")
      ->capture_default_str();
  cmd.add_option("--max-room", o.rooms.max_room_size, "rooms: largest room side [cells]")
      ->capture_default_str();
  cmd.add_option("--door", o.rooms.door_width, "rooms: door width [cells]")->capture_default_str();
  cmd.add_option("--corridor", o.maze.corridor_width, "maze: corridor width [cells]")
      ->capture_default_str();
  cmd.add_option("--wall", o.maze.wall_thickness, "maze: wall thickness [cells]")
      ->capture_default_str();
  cmd.add_option("--loops", o.maze.loop_fraction, "maze: fraction of remaining walls opened")
      ->capture_default_str();
  cmd.add_option("--fp-corridor", o.floorplan.corridor_width, "floorplan: corridor width [cells]")
      ->capture_default_str();
  cmd.add_option("--fp-min-room", o.floorplan.min_room_size,
                 "floorplan: smallest room side [cells]")
      ->capture_default_str();
  cmd.add_option("--fp-max-room", o.floorplan.max_room_size, "floorplan: largest room side [cells]")
      ->capture_default_str();
  cmd.add_option("--fp-door", o.floorplan.door_width, "floorplan: door width [cells]")
      ->capture_default_str();
  cmd.add_option("--fp-notches", o.floorplan.notches,
                 "floorplan: notches cut into the outline (0: a rectangle)")
      ->capture_default_str();
  cmd.add_option("--fp-notch-size", o.floorplan.notch_size,
                 "floorplan: largest notch side, fraction of the map side")
      ->capture_default_str();
  cmd.add_option("--furniture", o.floorplan.furniture,
                 "floorplan: fraction of each room's floor covered by furniture (0: none)")
      ->capture_default_str();
}

void addReadOptions(CLI::App& cmd, io::MapReadOptions& options) {
  cmd.add_option("--resolution", options.resolution,
                 "HouseExpo plans (.json): cell size to rasterise at [m / cell]")
      ->capture_default_str();
  cmd.add_option_function<std::string>(
         "--image-rule",
         [&options](const std::string& text) {
           options.image_rule = io::parseImageRule(text, "--image-rule");
         },
         "Images (.png, .pgm): auto (DungeonMaps when the start marker, grey 208, is "
         "present), plain (grey < 128 occupied) or dungeon (luma grey > 150 free)")
      ->default_str("auto");
  cmd.add_option("--downsample", options.downsample,
                 "Coarsen the map read by this factor, 1 .. 64 (a cell is occupied when any "
                 "cell under it is)")
      ->capture_default_str();
}

std::optional<Cell> parseCellOption(const std::string& option, const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::istringstream in(text);
  Cell c;
  char comma = 0;
  if (!(in >> c.x >> comma >> c.y) || comma != ',' || !(in >> std::ws).eof()) {
    throw ParameterError(option, text, "two integers X,Y");
  }
  return c;
}

}  // namespace scout::cli

#pragma once
/// Command-line options that describe a generated map, shared by the commands
/// that generate one (`scout map generate`, `scout run`).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "scout/grid/map_generator.hpp"
#include "scout/io/map_file.hpp"

namespace scout::cli {

struct MapOptions {
  std::string generator = "rectangles";
  int size = 50;
  int width = 0;
  int height = 0;
  double density = -1;
  double density_min = -1;
  double density_max = -1;
  int max_obstacle_size = RandomRectanglesParams{}.max_obstacle_size;
  RoomsParams rooms;
  MazeParams maze;
};

/// Registers --generator, --size, --width, --height and each generator's flags.
void addMapOptions(CLI::App& cmd, MapOptions& options);
/// Registers --resolution: the cell size at which HouseExpo plans (.json) are read.
void addReadOptions(CLI::App& cmd, io::MapReadOptions& options);
/// The generator parameters the options describe (validated when generating).
MapGeneratorParams toGeneratorParams(const MapOptions& options);

/// Parses "X,Y"; std::nullopt for an empty string; ParameterError naming
/// `option` otherwise.
std::optional<Cell> parseCellOption(const std::string& option, const std::string& text);

}  // namespace scout::cli

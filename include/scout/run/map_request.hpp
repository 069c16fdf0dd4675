#pragma once
/// A generated map described as `scout run` and `scout map generate` (and the
/// Python package's scout.generate) describe it: a generator name, a size and
/// each generator's parameters.

#include <string>

#include "scout/grid/map_generator.hpp"

namespace scout::run {

/// A generated map as `scout run` / `scout map generate` describe it.
struct MapRequest {
  std::string generator = "rectangles";
  int size = 50;            ///< side L of an L x L map [cells]
  int width = 0;            ///< [cells], overrides size when > 0
  int height = 0;           ///< [cells], overrides size when > 0
  double density = -1;      ///< rectangles: fixed occupied fraction (-1: unset)
  double density_min = -1;  ///< rectangles: lowest density of the drawn range (-1: unset)
  double density_max = -1;  ///< rectangles: highest density of the drawn range (-1: unset)
  int max_obstacle_size = RandomRectanglesParams{}.max_obstacle_size;  ///< [cells]
  RoomsParams rooms;
  MazeParams maze;
  FloorplanParams floorplan;
};

/// The generator parameters a request describes (validated when generating;
/// an unknown generator throws ParameterError).
MapGeneratorParams toGeneratorParams(const MapRequest& request);

}  // namespace scout::run

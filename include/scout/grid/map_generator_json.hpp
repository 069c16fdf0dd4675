#pragma once
/// A generator's parameters as JSON, the one form every record uses (run
/// summaries, experiment job parameters, dataset cards). Header-only, so
/// scout::core itself needs no JSON library; include it where nlohmann-json is.

#include <nlohmann/json.hpp>

#include "scout/grid/map_generator.hpp"

namespace scout {

/// {"generator": NAME, then that generator's own parameters}; the size is left
/// to the caller (a map set has several).
inline nlohmann::ordered_json mapGeneratorJson(const MapGeneratorParams& params) {
  nlohmann::ordered_json j;
  j["generator"] = mapGeneratorName(params);
  if (const auto* p = std::get_if<RandomRectanglesParams>(&params)) {
    j["density_min"] = p->density_min;
    j["density_max"] = p->density_max;
    j["max_obstacle_size"] = p->max_obstacle_size;
  } else if (const auto* r = std::get_if<RoomsParams>(&params)) {
    j["min_room_size"] = r->min_room_size;
    j["max_room_size"] = r->max_room_size;
    j["door_width"] = r->door_width;
  } else if (const auto* m = std::get_if<MazeParams>(&params)) {
    j["corridor_width"] = m->corridor_width;
    j["wall_thickness"] = m->wall_thickness;
    j["loop_fraction"] = m->loop_fraction;
  } else if (const auto* f = std::get_if<FloorplanParams>(&params)) {
    j["corridor_width"] = f->corridor_width;
    j["min_room_size"] = f->min_room_size;
    j["max_room_size"] = f->max_room_size;
    j["door_width"] = f->door_width;
    j["notches"] = f->notches;
    j["notch_size"] = f->notch_size;
    j["furniture"] = f->furniture;
  }
  return j;
}

}  // namespace scout
